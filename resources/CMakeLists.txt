# Shaders, icons and the knot name tables are compiled into the programs that use them (see ui/ and core/).
