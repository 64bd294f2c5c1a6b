cmake_minimum_required(VERSION 3.0.2)
project(warmup_project)

find_package(catkin REQUIRED)
catkin_python_setup()
# Pure Python: nothing to build against, but a package that depends on this one gets these
# at run time too (they are the exec_depends of package.xml that are catkin packages).
catkin_package(
  CATKIN_DEPENDS genpy geometry_msgs nav_msgs rosbag rosgraph_msgs rospy
    sensor_msgs std_msgs std_srvs tf2_ros visualization_msgs
)

# Every node script, listed by name so that catkin_lint (and a reader) can see it installed.
catkin_install_python(PROGRAMS
  scripts/bag_report
  scripts/bump_key
  scripts/bump_relay
  scripts/cmd_guard
  scripts/drive_square
  scripts/evaluate
  scripts/fsm
  scripts/neato_sim
  scripts/obstacle_avoid
  scripts/person_follow
  scripts/plot_run
  scripts/score
  scripts/teleop
  scripts/wall_follow
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Launch files, the rviz config and the worlds: found through the package's share directory
# (rospkg) in the devel space (the source folder) and the install space alike. "launch/./":
# its contents, also when launch is a link (the Makefile's workspace is made of links to the
# checkout), which "launch" or "launch/" would install as a link back into the checkout.
foreach(D launch rviz worlds)
  install(DIRECTORY ${D}/./ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${D})
endforeach()

# tools/ holds the developer's programs (run_tests.py, bench.py, soak.py, ...), run from the
# checkout with the interpreter named (`make test`, `make bench`); they are not installed.
#catkin_lint: ignore uninstalled_script

if(CATKIN_ENABLE_TESTING)
  # Tier 1, the unit tests of the pure code: pytest, no master (test/conftest.py puts
  # src/ on the path). catkin_run_tests_target is what catkin_add_nosetests itself calls:
  # the run is part of `catkin_make run_tests` and its JUnit file of catkin_test_results.
  # The real path of test/unit: in a workspace made of links to a checkout (the Makefile's),
  # conftest.py then finds the checkout's ../shared/bags as it does when run from there.
  get_filename_component(WARMUP_UNIT_DIR ${PROJECT_SOURCE_DIR}/test/unit REALPATH)
  set(WARMUP_UNIT_XML ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml)
  catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
    COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --junitxml=${WARMUP_UNIT_XML} ${WARMUP_UNIT_DIR}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

  # Tier 2, the rostests against the simulator.
  find_package(rostest REQUIRED)
  file(GLOB WARMUP_ROSTESTS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/test/rostest/*.test)
  foreach(T ${WARMUP_ROSTESTS})
    add_rostest(${T})
  endforeach()
endif()
