# The MuJoCo check (docs/simulation.md): every example exported to MJCF, loaded and pushed in
# MuJoCo 2.2.2 from Debian (libmujoco-dev). A few seconds.
find_package(mujoco REQUIRED)
add_executable(prehensile-simulation-tests MujocoAgreementTest.cpp)
target_link_libraries(prehensile-simulation-tests PRIVATE prehensile-core mujoco::mujoco GTest::gtest_main)
prehensile_test_source_dir(prehensile-simulation-tests)
gtest_discover_tests(prehensile-simulation-tests DISCOVERY_TIMEOUT 60)
