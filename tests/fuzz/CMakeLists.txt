# libFuzzer harnesses (clang, -DPLUME_FUZZ=ON; scripts/fuzz.sh builds and runs
# them). Seed corpora: corpus/<harness>/.
foreach(harness fuzz_scenario_loader fuzz_topic_cdr fuzz_results_readers)
  add_executable(${harness} ${harness}.cpp)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario_loader PRIVATE plume_scenarios)
target_link_libraries(fuzz_topic_cdr PRIVATE plume_sample_checks)
target_link_libraries(fuzz_results_readers PRIVATE plume_report plume_scenarios)
