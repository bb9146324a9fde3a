# render_test: pixel checks, golden images, PNG read-back and determinism of render/.
satsim_add_test(render_test
  SOURCES smoke_test.cpp
  LIBS satsim_render PNG::PNG)
