# The satsim tool's own parts: progress lines on a fake clock (app/progress_line.h).
satsim_add_test(app_test SOURCES progress_line_test.cpp LIBS satsim_progress)
