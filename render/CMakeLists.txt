# Offscreen rendering (OSMesa only: linking libGL as well would send every call to a
# library without a context), PNG (libpng), video (ffmpeg) and plots (gnuplot).
# Sees plain snapshots; knows nothing of sim/ or learning/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
add_library(anticipate_render renderer.cpp png.cpp video.cpp)
target_include_directories(anticipate_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anticipate_render PUBLIC Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::OSMESA PNG::PNG)
