# render_test: pixel checks, golden images, PNG read-back and determinism of render/.
satsim_add_test(render_test
  SOURCES
    test_scenes.cpp
    camera_test.cpp
    golden.cpp
    png_io_test.cpp
    image_test.cpp
    font_atlas_test.cpp
    renderer_test.cpp
    car_scene_test.cpp
    hud_test.cpp
    time_series_test.cpp
    line_chart_test.cpp
    axis_ticks_test.cpp
    policy_map_test.cpp
    chart_ink_test.cpp
    episode_test.cpp
    gridworld_picture_test.cpp
    determinism_test.cpp
  LIBS satsim_render)
