#include "sweep/model_backend.hpp"

#include "furuta/tools/compiled_dynamics_model.hpp"
#include "furuta/tools/program_model.hpp"

#include <map>
#include <mutex>

namespace furuta::sweep {
namespace {

template <class M>
class Holder final : public ParametricModel {
 public:
  Holder(M model, std::string backend) : model_(std::move(model)), backend_(std::move(backend)) {}
  const DynamicsModel& model() const override { return model_; }
  void set(const std::string& name, double value) override { model_.set_parameter(name, value); }
  std::unique_ptr<ParametricModel> clone() const override { return std::make_unique<Holder>(model_, backend_); }
  std::string backend() const override { return backend_; }

 private:
  M model_;
  std::string backend_;
};

// One compile per spec (its bytes and overrides) in a process: studies of the same spec share
// the library (each model keeps its own parameters).
std::shared_ptr<const CompiledModelLibrary> compiled_library(const ModelSpec& spec) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const CompiledModelLibrary>> cache;
  std::string key = spec.source_path + '\0' + spec.source_text;
  for (const std::string& o : spec.overrides) key += '\0' + o;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (!slot) slot = CompiledModelLibrary::compile(spec);
  return slot;
}

}  // namespace

std::unique_ptr<ParametricModel> make_parametric_model(const ModelSpec& spec, ModelBackend backend) {
  if (backend != ModelBackend::kInterpreted) {
    try {
      return std::make_unique<Holder<CompiledDynamicsModel>>(CompiledDynamicsModel(compiled_library(spec)), "compiled");
    } catch (const std::runtime_error&) {
      if (backend == ModelBackend::kCompiled) throw;
    }
  }
  return std::make_unique<Holder<ProgramModel>>(make_program_model(spec), "interpreted");
}

}  // namespace furuta::sweep
