# Sourced by scripts/test.sh and scripts/fuzz.sh: sanitizer options for
# build-asan, build-tsan and build-fuzz. A report stops the program with a non-zero status.
ci_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="abort_on_error=0:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$ci_dir/lsan.supp:print_suppressions=0"
# build-tsan: stop at the first data race (exit status 66).
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
