vnect_module(skeleton
  SOURCES skeleton_topology.cc hand_topology.cc skeleton.cc kinematics.cc skeleton_calibrator.cc
  PUBLIC_DEPS vnect_core vnect_geometry Eigen3::Eigen)

vnect_test(skeleton_test
  SOURCES skeleton_test.cc skeleton_topology_test.cc kinematics_test.cc skeleton_calibrator_test.cc humanoid_bones_test.cc
  DEPS vnect_skeleton vnect_geometry)
