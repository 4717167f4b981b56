# Bad input: every file of tests/data/bad (cases.json) through obscura-render and through
# loadScene in-process; confinement and --allow-outside; deep hierarchies.
obscura_add_gtest(robustness_tests
  bad_input_test.cpp
  confinement_test.cpp)
add_dependencies(robustness_tests obscura-render)
