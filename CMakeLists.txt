cmake_minimum_required(VERSION 3.0.2)
project(cae_explore)

# Only the message packages our .msg files build on are needed at build time; the nodes'
# other message types are run dependencies (package.xml).
find_package(catkin REQUIRED COMPONENTS
  message_generation
  std_msgs
  geometry_msgs
)

# The Python package lives in src/cae_explore; catkin merges it with the generated messages.
catkin_python_setup()

add_message_files(
  FILES
  Candidate.msg
  Contact.msg
  CandidateArray.msg
  ExplorationStatus.msg
  Pedestrian.msg
  PedestrianArray.msg
  People.msg
  TrackedPerson.msg
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs
)

catkin_install_python(PROGRAMS
  nodes/sim_node
  nodes/explorer_node
  nodes/policy_node
  nodes/record_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

install(DIRECTORY launch params worlds rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
# The actors and their cards; training logs and checkpoints stay in the source tree.
install(DIRECTORY models
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
  PATTERN "runs" EXCLUDE
  PATTERN "*.pt" EXCLUDE
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/sim.test)
  add_rostest(test/rostest/explorer.test)
  add_rostest(test/rostest/explorer_bad_input.test)
  add_rostest(test/rostest/policy.test)
  add_rostest(test/rostest/explore_corridor.test)
  add_rostest(test/rostest/scan_loss.test)
  add_rostest(test/rostest/faults.test)
  add_rostest(test/rostest/explore_contact.test)
  add_rostest(test/rostest/shield.test)
  add_rostest(test/rostest/explore_laser_utm30lx.test)
  add_rostest(test/rostest/explore_laser_reversed.test)
  add_rostest(test/rostest/explore_laser_mount_tf.test)
  add_rostest(test/rostest/explore_drift.test)
  add_rostest(test/rostest/explore_slam.test)
  add_rostest(test/rostest/explore_frontier.test)
endif()
