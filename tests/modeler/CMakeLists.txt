# Tests of furuta::modeler: the spec format and the code generator's pieces.
add_subdirectory(spec)
add_subdirectory(codegen)
