# Reference-model tests: one Boost.Test suite per block and the
# validation against OpenCV's ORB on real frames (test_opencv_*). All run from the repository
# root (test data paths are relative to it).
set(ORBVP_MODEL_TESTS resize fast moments orientation gaussian descriptor extractor feature_selection rs_brief)
set(ORBVP_OPENCV_TESTS opencv_resize opencv_fast opencv_orientation opencv_gaussian opencv_descriptor
    opencv_rotation opencv_matching)

foreach(t ${ORBVP_MODEL_TESTS} ${ORBVP_OPENCV_TESTS})
  orbvp_add_test(test_${t} SOURCES test_${t}.cpp LIBS orbvp_model ${OpenCV_LIBS})
endforeach()
target_link_libraries(test_opencv_matching PRIVATE Eigen3::Eigen)
set_property(TEST test_opencv_matching APPEND PROPERTY LABELS slow)
# The bundled scenarios (scenario files, so the platform's library) on the Oxford pairs.
orbvp_add_test(test_opencv_architectures SOURCES test_opencv_architectures.cpp LIBS orbvp_platform ${OpenCV_LIBS}
               Eigen3::Eigen LABELS slow)
