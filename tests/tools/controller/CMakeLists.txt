# The exported firmware controller, compiled as plain C++ on the host, against the CVODE
# plant (software in the loop), and its safety behaviour.
furuta_add_model(single_fw_controller SPEC ${PROJECT_SOURCE_DIR}/examples/furuta_single.yaml
                 NAME furuta_single_fw CONTROLLER)
target_compile_options(single_fw_controller PRIVATE -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti)
furuta_add_gtest(controller_sil_test SOURCES controller_sil_test.cpp
                 LIBS single_fw_controller furuta::furuta_single furuta::tools)
furuta_add_gtest(controller_config_test SOURCES controller_config_test.cpp LIBS furuta::tools)
# The same export compiled and loaded at run time (ExportedControllerLibrary) against it bit
# for bit; a double export and the double pendulum's planned controller loaded likewise.
furuta_add_gtest(exported_controller_test SOURCES exported_controller_test.cpp
                 LIBS single_fw_controller furuta::furuta_single furuta::tools)

# The same controller with the rig's "motor off on leaving the window", in double.
furuta_add_model(single_fw_controller_off SPEC ${PROJECT_SOURCE_DIR}/examples/furuta_single.yaml
                 NAME furuta_single_off CONTROLLER
                 CONTROLLER_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/window_off.yaml)
target_compile_options(single_fw_controller_off PRIVATE -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti)
furuta_add_gtest(controller_window_test SOURCES controller_window_test.cpp LIBS single_fw_controller_off)

# The operator stop on the sample it is seen, whatever else it brings, in every variant: the
# default controller, the window-off one, the thesis's swing-up law and the double pendulum.
furuta_add_model(single_fw_controller_thesis SPEC ${PROJECT_SOURCE_DIR}/examples/furuta_single.yaml
                 NAME furuta_single_thesis CONTROLLER
                 CONTROLLER_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/thesis_law.yaml)
target_compile_options(single_fw_controller_thesis PRIVATE -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti)
furuta_add_model(double_fw_controller SPEC ${PROJECT_SOURCE_DIR}/examples/furuta_double.yaml
                 NAME furuta_double_fw CONTROLLER)
target_compile_options(double_fw_controller PRIVATE -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti)
furuta_add_gtest(controller_stop_test SOURCES controller_stop_test.cpp
                 LIBS single_fw_controller single_fw_controller_off single_fw_controller_thesis
                      double_fw_controller)
