add_executable(riser main.cpp)
target_link_libraries(riser PRIVATE riser_core riser_warnings)
target_include_directories(riser PRIVATE ${CLI11_INCLUDE_DIR})
