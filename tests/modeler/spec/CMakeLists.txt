# Spec format tests: parsing the shipped examples, the expression language, every class of
# error (with exact locations), the n-link spec generator and the documented limits.
foreach(name IN ITEMS spec_parser_test spec_errors_test n_link_spec_test expression_parser_test
                    spec_limits_test)
  furuta_add_gtest(${name} SOURCES ${name}.cpp LIBS furuta::modeler)
endforeach()
