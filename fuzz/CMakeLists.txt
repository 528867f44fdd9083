# libFuzzer targets for every parser that reads what users bring (issue: reliability).
# Built only with clang and -DMOTIONSKETCH_FUZZ=ON; scripts/fuzz.sh builds and runs them.
foreach(target fuzz_bvh fuzz_asfamc fuzz_catalog fuzz_assimp fuzz_sketch fuzz_project)
    add_executable(${target} ${target}.cpp FuzzSupport.h)
    target_link_libraries(${target} PRIVATE motionsketch_core motionsketch_warnings)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
