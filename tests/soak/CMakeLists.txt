# The generated-plan soak (issue 13): `yalta_gen_soak --seeds 20000` runs every oracle on
# that many seeds and prints the counts; not a test (it takes a while).
add_executable(yalta_gen_soak gen_soak.cpp)
target_link_libraries(yalta_gen_soak PRIVATE yalta_gen yalta::warnings)
