cmake_minimum_required(VERSION 3.0.2)
project(warmup_project)

find_package(catkin REQUIRED COMPONENTS rospy)
catkin_python_setup()
catkin_package()

file(GLOB WARMUP_SCRIPTS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scripts/*)
catkin_install_python(PROGRAMS ${WARMUP_SCRIPTS}
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY launch rviz worlds
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB WARMUP_ROSTESTS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/test/rostest/*.test)
  foreach(T ${WARMUP_ROSTESTS})
    add_rostest(${T})
  endforeach()
endif()
