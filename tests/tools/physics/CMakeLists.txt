# Physics tests: closed forms, invariants, energy conservation, Jacobians, and equivalence of
# generated code, symbolic evaluation and the numeric rigid-body reference.
set(FURUTA_PHYSICS_LIBS furuta::tools
    furuta::furuta_single furuta::furuta_double furuta::furuta_triple)
foreach(test IN ITEMS trig_basis_test closed_form_test equivalence_test invariants_test jacobian_test
                  energy_conservation_test general_chain_test)
  furuta_add_gtest(${test} SOURCES ${test}.cpp LIBS ${FURUTA_PHYSICS_LIBS})
endforeach()

# Coulomb friction and torque offsets (single_coulomb.yaml): the model generated at build time,
# warning-free like the committed models, against the program, the symbolic model and
# RigidBodyModel; Jacobians; the energy balance.
# Also in float with the parameters baked in (the firmware's form).
furuta_add_model(single_coulomb SPEC single_coulomb.yaml)
furuta_add_model(single_coulomb_float SPEC single_coulomb.yaml FLOAT BAKE_PARAMETERS)
foreach(model IN ITEMS single_coulomb single_coulomb_float)
  target_compile_options(${model} PRIVATE ${FURUTA_WARNINGS} -Werror)
endforeach()
furuta_add_gtest(coulomb_friction_test SOURCES coulomb_friction_test.cpp
                 LIBS ${FURUTA_PHYSICS_LIBS} single_coulomb single_coulomb_float)
