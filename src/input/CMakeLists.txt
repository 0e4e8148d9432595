# OpenCV's videoio (FFmpeg, V4L2) is not in the browser build, where
# input.mode = video and camera say so (makeFrameSource).
set(_te_videoio_sources VideoSource.cpp CameraSource.cpp)
if(EMSCRIPTEN)
  set(_te_videoio_sources "")
endif()
te_add_module(input
  SOURCES
    PixelFormat.cpp
    ConvertReference.cpp
    ConvertFast.cpp
    ConvertAvx2.cpp
    ConvertAvx512.cpp
    ThreadPool.cpp
    FrameMailbox.cpp
    ParallelConverter.cpp
    Calibration.cpp
    SceneCamera.cpp
    Trajectory.cpp
    MarkerRasteriser.cpp
    Degradations.cpp
    SyntheticScene.cpp
    FrameSource.cpp
    ImageListSource.cpp
    LiveSource.cpp
    SyntheticSource.cpp
    PrefetchSource.cpp
    InputOptions.cpp
    ${_te_videoio_sources}
  PUBLIC_LIBS thirdeye::core opencv_core
  PRIVATE_LIBS thirdeye::config thirdeye::markers opencv_imgproc opencv_imgcodecs ${TE_OPENCV_VIDEOIO} opencv_calib3d
    opencv_aruco Threads::Threads)

# The per-pixel loops (conversion kernels; the synthetic scene's rays, table,
# marker maps and degradations) are written for the auto-vectoriser; -O3 lets
# it work even in RelWithDebInfo builds.
set_source_files_properties(ConvertFast.cpp ConvertAvx2.cpp ConvertAvx512.cpp SceneCamera.cpp
  SyntheticScene.cpp MarkerRasteriser.cpp Degradations.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
