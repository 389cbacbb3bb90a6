# Unit tests of the modeler's pieces: deterministic
# polynomials and their printing, the straight-line program builder, the template engine.
foreach(name IN ITEMS poly_test slp_test template_engine_test)
  furuta_add_gtest(${name} SOURCES ${name}.cpp LIBS furuta::modeler)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/modeler/src)
endforeach()
