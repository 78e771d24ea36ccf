# overunder-bench: Google Benchmark, one executable, lands in <build>/bin/. Every source is named here (a
# missing file fails the configure step; a new one must be added). The render and pick benchmarks
# (bench_render.cpp), the undo benchmark (bench_undo.cpp) and the app benchmarks (bench_app.cpp: a main
# window, synthesized input through Qt Test) need the view's library.
add_executable(overunder-bench
    bench_app.cpp
    bench_drag.cpp
    bench_knot.cpp
    bench_layers.cpp
    bench_physics.cpp
    bench_render.cpp
    bench_settle.cpp
    bench_swap.cpp
    bench_undo.cpp
    BenchApplication.h
)
target_link_libraries(overunder-bench PRIVATE overunder::core benchmark::benchmark_main overunder::ui
    Qt6::Test)
# The scenes the tests build too (tests/TestScenes.h).
target_include_directories(overunder-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(overunder-bench PRIVATE OVERUNDER_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    OVERUNDER_CLI="$<TARGET_FILE:overunder-cli>")
add_dependencies(overunder-bench overunder-cli)
overunder_target_defaults(overunder-bench)
