# Frame sources (video files, cameras, image sequences, URLs), overlay drawing, video output.
vnect_module(video
  SOURCES frame_source.cc overlay.cc video_writer.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_skeleton opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

vnect_test(video_test
  SOURCES frame_source_test.cc overlay_test.cc video_writer_test.cc
  DEPS vnect_video vnect_io)
