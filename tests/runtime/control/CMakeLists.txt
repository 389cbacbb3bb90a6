# Linear analysis and controllers: c2d, linearize, controllability/PBH, DARE, CARE, LQR, pole
# placement; and the thesis's double-pendulum study.
foreach(t IN ITEMS c2d linearize controllability pbh_units dare care lqr place tvlqr)
  furuta_add_gtest(${t}_test SOURCES ${t}_test.cpp control_test_util.hpp
    LIBS furuta::runtime furuta::furuta_single furuta::furuta_double)
endforeach()
furuta_add_gtest(thesis_double_lqr_test SOURCES thesis_double_lqr_test.cpp control_test_util.hpp
  LIBS furuta::runtime furuta::furuta_double)
