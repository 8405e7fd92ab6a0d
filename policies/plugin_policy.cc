// C-ABI plug-ins: dlopen, check the versioned function table, call it with views of the batch.

#include <dlfcn.h>

#include <cstring>
#include <stdexcept>

#include "policies/plugin_policy.h"
#include "unipoint/policy_plugin.h"

namespace unipoint {
namespace {

static_assert(UNIPOINT_OBS_SPEC_VERSION == kObservationSpecVersion,
              "policy_plugin.h and engine/observation.h disagree on the spec version");
// ABI 1 carries fields 0..6; the gait clock (7) came later and is not offered to C plug-ins
// (their table could not hold it without changing the struct's size)
static_assert(UNIPOINT_OBS_FIELD_COUNT == 7 && UNIPOINT_OBS_FIELD_COUNT <= kNumObsFields);
constexpr ObsFieldMask kAbiFields = (1u << UNIPOINT_OBS_FIELD_COUNT) - 1;
static_assert(UNIPOINT_OBS_TOKENS == static_cast<int>(ObsField::kTokens));
static_assert(UNIPOINT_OBS_PRIVILEGED == static_cast<int>(ObsField::kPrivileged));

class PluginPolicy final : public Policy {
 public:
  PluginPolicy(const std::filesystem::path& library, const std::string& config, int max_batch)
      : path_(library.string()), max_batch_(max_batch) {
    const auto fail = [&](const std::string& what) {
      if (handle_) dlclose(handle_);
      throw std::runtime_error("plug-in library '" + path_ + "': " + what);
    };
    // a bare file name would make dlopen search the library path instead of the named file
    const std::string open_path = library.has_parent_path() ? path_ : "./" + path_;
    handle_ = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
      const char* e = dlerror();
      throw std::runtime_error("plug-in library '" + path_ + "': cannot be loaded (" +
                               (e ? e : "unknown error") + ")");
    }
    void* entry = dlsym(handle_, UNIPOINT_PLUGIN_ENTRY);
    if (!entry) fail("does not export " UNIPOINT_PLUGIN_ENTRY "()");
    UnipointPolicyPluginEntry fn;
    std::memcpy(&fn, &entry, sizeof fn);  // object pointer to function pointer, as POSIX allows
    table_ = fn();
    if (!table_) fail(UNIPOINT_PLUGIN_ENTRY "() returned NULL");
    if (table_->abi_version != UNIPOINT_PLUGIN_ABI_VERSION)
      fail("ABI version " + std::to_string(table_->abi_version) + ", this build speaks " +
           std::to_string(UNIPOINT_PLUGIN_ABI_VERSION));
    if (table_->struct_size < sizeof(UnipointPolicyPlugin))
      fail("function table of " + std::to_string(table_->struct_size) + " bytes, expected " +
           std::to_string(sizeof(UnipointPolicyPlugin)));
    if (table_->obs_spec_version != kObservationSpecVersion)
      fail("written for observation spec " + std::to_string(table_->obs_spec_version) +
           ", this build provides spec " + std::to_string(kObservationSpecVersion));
    if (table_->action_dim != kNumActions)
      fail("action_dim " + std::to_string(table_->action_dim) + ", expected 23");
    if (!table_->create || !table_->act || !table_->destroy)
      fail("create, act and destroy must not be NULL");
    if (table_->fields & ~kAbiFields) fail("asks for observation fields that plug-in ABI 1 does not carry");
    inputs_.fields = table_->fields;
    if (table_->num_tokens > 0) inputs_.num_tokens = table_->num_tokens;
    plugin_name_ = table_->name ? table_->name : "unnamed";
    char err[512] = {0};
    instance_ = table_->create(config.c_str(), max_batch, err, sizeof err);
    if (!instance_) fail("create() failed: " + std::string(err));
  }

  ~PluginPolicy() override {
    if (instance_) table_->destroy(instance_);
    if (handle_) dlclose(handle_);
  }

  std::string name() const override { return "plugin:" + path_ + " (" + plugin_name_ + ")"; }
  PolicyInputs inputs() const override { return inputs_; }

  void reset(std::span<const int> env_ids) override {
    if (!table_->reset) return;
    std::vector<std::int32_t> ids(env_ids.begin(), env_ids.end());
    table_->reset(instance_, ids.data(), static_cast<std::int32_t>(ids.size()));
  }

  PolicyResult act(const Observation& obs, ActMode mode, RandomEngine*, ActionBatch* out) override {
    if (mode != ActMode::kMean)
      return {PolicyStatus::kError, "policy '" + name() + "': plug-ins act by mean only"};
    if (obs.batch > max_batch_)
      return {PolicyStatus::kError, "policy '" + name() + "': batch " + std::to_string(obs.batch) +
                                        " exceeds max_batch " + std::to_string(max_batch_)};
    try {
      obs.validate(inputs_.fields, inputs_.num_tokens);
    } catch (const std::runtime_error& e) {
      return {PolicyStatus::kError, "policy '" + name() + "': " + e.what()};
    }
    UnipointObservation view{};
    view.spec_version = kObservationSpecVersion;
    view.batch = obs.batch;
    for (int i = 0; i < UNIPOINT_OBS_FIELD_COUNT; ++i) {
      if (!(inputs_.fields & (1u << i))) continue;
      const FloatTensor& t = obs.field(static_cast<ObsField>(i));
      view.fields[i].data = t.data.data();
      view.fields[i].ndim = static_cast<std::int32_t>(t.shape.size());
      for (std::size_t d = 0; d < t.shape.size() && d < 4; ++d) view.fields[i].shape[d] = t.shape[d];
    }
    const std::int64_t capacity = static_cast<std::int64_t>(obs.batch) * kNumActions;
    std::vector<float> buffer(static_cast<std::size_t>(capacity), 0.0f);
    std::int64_t written = 0;
    char err[512] = {0};
    const std::int32_t rc =
        table_->act(instance_, &view, buffer.data(), capacity, &written, err, sizeof err);
    if (rc != UNIPOINT_PLUGIN_OK)
      return {PolicyStatus::kError, "policy '" + name() + "': act() returned " +
                                        std::to_string(rc) + ": " + err};
    if (written != capacity)
      return {PolicyStatus::kWrongShape, "policy '" + name() + "': act() wrote " +
                                             std::to_string(written) + " floats, expected " +
                                             std::to_string(capacity) + " (" +
                                             std::to_string(obs.batch) + " x 23)"};
    out->actions.shape = {obs.batch, kNumActions};
    out->actions.data = std::move(buffer);
    return check_actions(out->actions, obs.batch, kNumActions, name());
  }

 private:
  std::string path_, plugin_name_;
  int max_batch_;
  void* handle_ = nullptr;
  const UnipointPolicyPlugin* table_ = nullptr;
  void* instance_ = nullptr;
  PolicyInputs inputs_;
};

}  // namespace

std::unique_ptr<Policy> open_plugin_policy(const std::filesystem::path& library,
                                           const std::string& config, int max_batch) {
  return std::make_unique<PluginPolicy>(library, config, max_batch);
}

}  // namespace unipoint
