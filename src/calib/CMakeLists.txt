# Calibration is a desktop tool (`thirdeye calibrate`, sheets through cairo):
# the browser build has no calib module.
if(EMSCRIPTEN)
  return()
endif()
te_add_module(calib
  SOURCES
    OutputFolder.cpp      # output paths checked before the work
    SheetLayout.cpp       # printable sheets: where everything goes (mm)
    SheetWriter.cpp       # cairo: PDF, SVG, PNG; board .plf
    ImageList.cpp         # files, globs, folders
    CoverageReport.cpp    # where the corners are
    Calibrator.cpp        # detection, checks, fit, outliers
    CameraFile.cpp        # OpenCV FileStorage output
    CalibrationJob.cpp    # what `thirdeye calibrate` runs
  PUBLIC_LIBS thirdeye::core thirdeye::markers opencv_core opencv_aruco
  PRIVATE_LIBS opencv_imgproc opencv_imgcodecs opencv_videoio opencv_calib3d
               PkgConfig::cairo PkgConfig::apriltag)
