# Energy swing-up, the supervisor's switch to LQR + EKF, and the swingup scenario: outcomes
# asserted (caught, held, torque within its limit), never run times.
furuta_add_gtest(swingup_test SOURCES swingup_test.cpp
                 LIBS furuta::tools furuta::furuta_single furuta::furuta_double)
# The planned swing-up of the double and triple and the double's transitions.
furuta_add_gtest(planned_swingup_test SOURCES planned_swingup_test.cpp LIBS furuta::tools)
