# render: OSMesa off-screen pictures written as PNG. Never includes Bullet.
# GL, FreeType and libpng stay private: public headers expose plain structs only.
add_library(satsim_render STATIC
  image.cpp
  png_io.cpp
  camera.cpp
  font_atlas.cpp
  renderer.cpp
  car_scene.cpp
  hud.cpp
  axis_ticks.cpp
  time_series.cpp
  line_chart.cpp
  policy_map.cpp
  episode.cpp
  gridworld_picture.cpp)
target_link_libraries(satsim_render
  PUBLIC satsim_core Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PNG::PNG PkgConfig::FREETYPE satsim_warnings)
