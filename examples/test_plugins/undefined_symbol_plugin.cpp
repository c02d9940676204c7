// Test fixture: needs a symbol no swarmform executable defines, so dlopen(RTLD_NOW) must refuse it.
namespace swarmform::planners {
class PlannerRegistry;
int functionTheHostDoesNotHave(PlannerRegistry* registry);
}  // namespace swarmform::planners

extern "C" int swarmform_register_planners(swarmform::planners::PlannerRegistry* registry) {
  return swarmform::planners::functionTheHostDoesNotHave(registry);
}
