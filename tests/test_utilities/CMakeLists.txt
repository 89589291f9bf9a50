# Shared test systems and tools (the allocation counter replaces malloc: link it only into test
# binaries that count allocations).
add_library(rcdpr_test_systems INTERFACE)
target_link_libraries(rcdpr_test_systems INTERFACE rcdpr::systems)
target_compile_definitions(rcdpr_test_systems INTERFACE RCDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(rcdpr_allocation_counter STATIC allocation_counter.cc)
target_include_directories(rcdpr_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rcdpr_allocation_counter PRIVATE rcdpr_compile_options)
