wake_add_gtest(vortex_tests
  SOURCES filament_set_test.cpp biot_savart_test.cpp self_induction_test.cpp
  LIBS wake_vortex)
