# libFuzzer targets: configure with clang, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DYALTA_FUZZ=ON -DYALTA_CORE_ONLY=ON
# (YALTA_FUZZ turns on ASan+UBSan and coverage instrumentation for the whole build).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "YALTA_FUZZ needs clang (libFuzzer): set CC=clang CXX=clang++")
endif()
add_executable(yalta_fuzz_language fuzz_language.cpp)
target_link_libraries(yalta_fuzz_language PRIVATE yalta::core yalta::cli yalta::warnings)
target_link_options(yalta_fuzz_language PRIVATE -fsanitize=fuzzer)

add_executable(yalta_fuzz_script fuzz_script.cpp)
target_link_libraries(yalta_fuzz_script PRIVATE yalta::core yalta::warnings)
target_link_options(yalta_fuzz_script PRIVATE -fsanitize=fuzzer)

add_executable(yalta_fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(yalta_fuzz_checkpoint PRIVATE yalta::core yalta::warnings)
target_link_options(yalta_fuzz_checkpoint PRIVATE -fsanitize=fuzzer)

add_executable(yalta_fuzz_run fuzz_run.cpp)
target_link_libraries(yalta_fuzz_run PRIVATE yalta::core yalta::warnings)
target_link_options(yalta_fuzz_run PRIVATE -fsanitize=fuzzer)
