// Test fixture: a shared library without the swarmform_register_planners entry point.
extern "C" int swarmform_register_planner(void*) { return 0; }  // misspelt on purpose
