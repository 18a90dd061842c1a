vnect_module(filter
  SOURCES one_euro_filter.cc joints_filter.cc
  PUBLIC_DEPS vnect_core)

vnect_test(filter_test
  SOURCES one_euro_filter_test.cc joints_filter_test.cc
  DEPS vnect_filter)

vnect_benchmark(filter_benchmark
  SOURCES one_euro_filter_benchmark.cc
  DEPS vnect_filter)
