# Tests of furuta::tools (what needs both the modeler and the runtime) and of the furuta command.
foreach(area IN ITEMS program physics swingup studies controller cli sweep regressor identification)
  add_subdirectory(${area})
endforeach()
