file(GLOB CESF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cesf_bench ${CESF_BENCH_SOURCES})
target_link_libraries(cesf_bench PRIVATE cesf_lib benchmark::benchmark)
target_compile_definitions(cesf_bench PRIVATE CESF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
