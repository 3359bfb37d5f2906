# expect: : error: the world file is empty; expected a map of keys such as name, arena, robot and obstacles
# nothing but comments
