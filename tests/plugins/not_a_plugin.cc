// A shared library with no dynav_plugin_info: LoadPlugin refuses it.
extern "C" int not_a_plugin_answer() { return 42; }
