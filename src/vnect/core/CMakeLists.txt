vnect_module(core
  SOURCES status.cc joints.cc ground.cc
  PUBLIC_DEPS Eigen3::Eigen glog::glog)

vnect_test(core_test
  SOURCES status_test.cc joints_test.cc
  DEPS vnect_core)
