# The application layer: the framework schema (Parameters.cpp), the App
# run loop, 2D overlay, output sinks, runApp().
te_add_module(app
  SOURCES Parameters.cpp AppOptions.cpp AppArguments.cpp App.cpp FramePipeline.cpp Overlay.cpp
          Sink.cpp RunApp.cpp
  PUBLIC_LIBS thirdeye::config thirdeye::core thirdeye::input thirdeye::tracking
              thirdeye::platform thirdeye::render opencv_core glm::glm Threads::Threads
  PRIVATE_LIBS CLI11::CLI11 opencv_imgproc opencv_imgcodecs ${TE_OPENCV_VIDEOIO} opencv_calib3d)
