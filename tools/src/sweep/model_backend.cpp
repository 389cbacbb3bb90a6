#include "sweep/model_backend.hpp"

#include "furuta/tools/program_model.hpp"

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

}  // namespace

std::unique_ptr<ParametricModel> make_parametric_model(const ModelSpec& spec, ModelBackend backend) {
  (void)backend;
  return std::make_unique<Holder<ProgramModel>>(make_program_model(spec), "interpreted");
}

}  // namespace furuta::sweep
