/* Example C-ABI policy plug-in: the "example linear policy" of docs/observation.md,
 *   a_j = clamp(b_j + sum_i W_ji x_i, -1, 1),  x = newest proprio frame (75) then command (3),
 *   W_ji = ((7 j + 3 i) mod 17 - 8) / 64,  b_j = (j - 11) / 32,
 * which the TorchScript and process examples implement too, so all three plug-in kinds can be
 * checked against each other and against the C++ reference in tests/policies.
 *
 * The config string (text after '?' in "plugin:libexample_linear_policy.so?mode=nan") selects a
 * deliberate fault for the fault-handling tests: mode=nan (NaN actions), mode=short (one action
 * missing per environment), mode=error (act reports an error). Build: any C99 compiler,
 *   cc -shared -fPIC -I policies/include example_linear_policy.c -o libexample_linear_policy.so
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "unipoint/policy_plugin.h"

enum { kIn = 78, kProprio = 75, kHistory = 5, kActions = 23 };
enum Mode { kNormal, kNan, kShort, kError };

typedef struct Instance {
  enum Mode mode;
  float w[kActions][kIn];
  float b[kActions];
  long calls;
} Instance;

static void* example_create(const char* config, int32_t max_batch, char* err, size_t err_len) {
  Instance* self;
  int j, i;
  enum Mode mode = kNormal;
  (void)max_batch;
  if (config && *config) {
    if (strcmp(config, "mode=nan") == 0) mode = kNan;
    else if (strcmp(config, "mode=short") == 0) mode = kShort;
    else if (strcmp(config, "mode=error") == 0) mode = kError;
    else {
      snprintf(err, err_len, "unknown config '%s' (expected mode=nan|short|error)", config);
      return NULL;
    }
  }
  self = (Instance*)calloc(1, sizeof(Instance));
  if (!self) {
    snprintf(err, err_len, "out of memory");
    return NULL;
  }
  self->mode = mode;
  for (j = 0; j < kActions; ++j) {
    for (i = 0; i < kIn; ++i) self->w[j][i] = (float)((7 * j + 3 * i) % 17 - 8) / 64.0f;
    self->b[j] = (float)(j - 11) / 32.0f;
  }
  return self;
}

static void example_reset(void* self, const int32_t* env_ids, int32_t count) {
  (void)self; (void)env_ids; (void)count; /* stateless */
}

static int32_t example_act(void* handle, const UnipointObservation* obs, float* actions,
                           int64_t capacity, int64_t* written, char* err, size_t err_len) {
  Instance* self = (Instance*)handle;
  const UnipointTensor* hist = &obs->fields[UNIPOINT_OBS_PROPRIO_HISTORY];
  const UnipointTensor* cmd = &obs->fields[UNIPOINT_OBS_COMMAND];
  int per_env = self->mode == kShort ? kActions - 1 : kActions;
  int b, j, i;
  *written = 0;
  if (self->mode == kError) {
    snprintf(err, err_len, "example plug-in asked to fail (mode=error)");
    return UNIPOINT_PLUGIN_ERROR;
  }
  if (!hist->data || !cmd->data || hist->ndim != 3 || hist->shape[1] != kHistory ||
      hist->shape[2] != kProprio) {
    snprintf(err, err_len, "expected proprio_history [B, 5, 75] and command [B, 3]");
    return UNIPOINT_PLUGIN_ERROR;
  }
  if (capacity < (int64_t)obs->batch * per_env) {
    snprintf(err, err_len, "action buffer too small");
    return UNIPOINT_PLUGIN_ERROR;
  }
  for (b = 0; b < obs->batch; ++b) {
    const float* x = hist->data + ((size_t)b * kHistory + (kHistory - 1)) * kProprio;
    const float* c = cmd->data + (size_t)b * 3;
    for (j = 0; j < per_env; ++j) {
      float acc = self->b[j];
      for (i = 0; i < kProprio; ++i) acc += self->w[j][i] * x[i];
      for (i = 0; i < 3; ++i) acc += self->w[j][kProprio + i] * c[i];
      if (acc > 1.0f) acc = 1.0f;
      if (acc < -1.0f) acc = -1.0f;
      actions[(size_t)b * per_env + j] = acc;
    }
    if (self->mode == kNan) actions[(size_t)b * per_env + 3] = NAN;
  }
  *written = (int64_t)obs->batch * per_env;
  ++self->calls;
  return UNIPOINT_PLUGIN_OK;
}

static void example_destroy(void* self) { free(self); }

static const UnipointPolicyPlugin kPlugin = {
    UNIPOINT_PLUGIN_ABI_VERSION,
    (uint32_t)sizeof(UnipointPolicyPlugin),
    "example_linear_c",
    UNIPOINT_OBS_SPEC_VERSION,
    (1u << UNIPOINT_OBS_PROPRIO_HISTORY) | (1u << UNIPOINT_OBS_COMMAND),
    0,
    kActions,
    example_create,
    example_reset,
    example_act,
    example_destroy,
};

const UnipointPolicyPlugin* unipoint_policy_plugin(void) { return &kPlugin; }
