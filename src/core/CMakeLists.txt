te_add_module(core
  SOURCES AtomicFile.cpp Log.cpp Stats.cpp InputFile.cpp ImageFile.cpp CameraModel.cpp Interrupt.cpp
  PUBLIC_LIBS Threads::Threads opencv_core glm::glm
  PRIVATE_LIBS opencv_imgcodecs opencv_calib3d)
