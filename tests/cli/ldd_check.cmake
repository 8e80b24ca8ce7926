# The binary must not pull in Qt or GTK (no highgui), nor libGL/libOpenGL (engine/README.md,
# "Rendering and GL"): a gl* symbol from those would compete with OSMesa's. Debian's libopencv_core
# needs libGLX (and so libGLdispatch), which export only glX* functions, no gl* entry points; they
# are allowed, as is libgdk_pixbuf (an image decoder FFmpeg brings, not GTK).
execute_process(COMMAND ldd ${CANDIDE} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd failed on ${CANDIDE}")
endif()
# Nor OpenCV's imgcodecs and videoio: the ~105 libraries behind them cost ~0.11 s of CPU at every
# start (issue 26); only the codecs module links them, opened when an image is read or written.
foreach(bad libQt libgtk "libgdk-" "libGL\\.so" "libOpenGL\\.so" "libOSMesa" opencv_highgui opencv_imgcodecs
        opencv_videoio)
  if(out MATCHES "${bad}")
    message(FATAL_ERROR "candide links ${bad}:\n${out}")
  endif()
endforeach()
