vnect_module(fitting
  SOURCES pose_model.cc pose_prior.cc near_plane_cost.cc cost_terms.cc retarget.cc root_solver.cc
          skeleton_fitter.cc skeleton_tracker.cc raw_baseline.cc root_filter.cc ground_cost_terms.cc
          foot_lock_solver.cc grounding_stage.cc height_from_floor.cc
          finger_limits.cc hand_fit.cc hand_observations.cc hand_tracker.cc hand_wrists.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_skeleton vnect_filter vnect_grounding Ceres::ceres Eigen3::Eigen)

vnect_test(fitting_test
  SOURCES pose_model_test.cc pose_prior_test.cc near_plane_cost_test.cc cost_terms_test.cc
          retarget_test.cc root_solver_test.cc skeleton_fitter_test.cc skeleton_tracker_test.cc
          root_filter_test.cc ground_cost_terms_test.cc grounding_stage_test.cc
          height_from_floor_test.cc
          hand_tracker_test.cc hand_wrists_test.cc
  DEPS vnect_fitting)

# On the shared motion-capture clips (synthesised observations).
vnect_test(fitting_clip_test
  SOURCES skeleton_tracker_clip_test.cc
  DEPS vnect_fitting vnect_eval vnect_io)

vnect_benchmark(skeleton_tracker_benchmark
  SOURCES skeleton_tracker_benchmark.cc
  DEPS vnect_fitting vnect_eval vnect_io)
