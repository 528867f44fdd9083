# Benchmarks print tables; they are not tests and assert nothing about time.
# Run: build/benchmarks/bench_import [DATA_DIR]   (default: $MOTIONSKETCH_DATA)
add_executable(bench_import bench_import.cpp)
target_link_libraries(bench_import PRIVATE motionsketch_core motionsketch_warnings)

# Run: build/benchmarks/bench_index [DATA_DIR]
add_executable(bench_index bench_index.cpp)
target_link_libraries(bench_index PRIVATE motionsketch_core motionsketch_warnings)

# Run: build/benchmarks/bench_retrieval [DATA_DIR]
add_executable(bench_retrieval bench_retrieval.cpp)
target_link_libraries(bench_retrieval PRIVATE motionsketch_core motionsketch_warnings)

# Run: build/benchmarks/bench_search [DATA_DIR]
add_executable(bench_search bench_search.cpp)
target_link_libraries(bench_search PRIVATE motionsketch_core motionsketch_warnings)

# The retrieval benchmark of DESIGN.md: synthesised sketch queries over the Bandai data.
# Run: build/benchmarks/bench_sketch [DATA_DIR] [QUERIES_PER_CLASS]
add_executable(bench_sketch bench_sketch.cpp)
target_link_libraries(bench_sketch PRIVATE motionsketch_core motionsketch_warnings)

# Issue 7's table: composed pairs of Bandai clips, joint jumps and foot sliding per transition.
# Run: build/benchmarks/bench_compose [DATA_DIR]
add_executable(bench_compose bench_compose.cpp)
target_link_libraries(bench_compose PRIVATE motionsketch_core motionsketch_warnings)

# The node graph's cost against its size (a chain of N Mirror nodes).
# Run: build/benchmarks/bench_graph [LARGEST_N]
add_executable(bench_graph bench_graph.cpp)
target_link_libraries(bench_graph PRIVATE motionsketch_core motionsketch_warnings)

# The graph's views (Node Graph panel, Output timeline) against the graph's size.
# Run: build/benchmarks/bench_graph_view [LARGEST_N]
add_executable(bench_graph_view bench_graph_view.cpp)
target_link_libraries(bench_graph_view PRIVATE motionsketch_widgets motionsketch_warnings)

# Run: build/benchmarks/bench_follow [DATA_DIR] [QUERIES]
add_executable(bench_follow bench_follow.cpp)
target_link_libraries(bench_follow PRIVATE motionsketch_core motionsketch_warnings)

# How soon the window answers a drawing: results and belts after pen-up, the Warp after a
# keyframe's joints move. Run under Xvfb or QT_QPA_PLATFORM=offscreen.
# Run: build/benchmarks/bench_window [DATA_DIR] [FIGURES]
add_executable(bench_window bench_window.cpp)
target_link_libraries(bench_window PRIVATE motionsketch_gui Qt6::Test motionsketch_warnings)

# Issue 25's routes: Bandai walks and runs bent onto routes drawn on the floor.
# Run: build/benchmarks/bench_route [DATA_DIR]
add_executable(bench_route bench_route.cpp)
target_link_libraries(bench_route PRIVATE motionsketch_core motionsketch_warnings)

# Issue 25's motion trails: retrieval with and without a trail drawn on the query.
# Run: build/benchmarks/bench_trails [DATA_DIR] [QUERIES_PER_CLASS]
add_executable(bench_trails bench_trails.cpp)
target_link_libraries(bench_trails PRIVATE motionsketch_core motionsketch_warnings)
