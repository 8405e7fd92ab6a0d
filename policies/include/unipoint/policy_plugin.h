/* UniPoint Bench policy plug-in ABI, version 1.
 *
 * A plug-in is a shared library exporting one C function,
 *
 *     const UnipointPolicyPlugin* unipoint_policy_plugin(void);
 *
 * that returns a static table of function pointers. The host loads it with dlopen(), checks
 * abi_version, struct_size and obs_spec_version, then calls create / reset / act / destroy.
 * Plain C99, no libtorch and no C++ runtime needed: a plug-in may be written in C, C++ or Rust
 * (#[repr(C)] mirrors of these structs and an `extern "C"` entry point).
 *
 * Observation fields, shapes, units and frames: docs/observation.md. All tensors are contiguous
 * row-major float32 with shape[0] = batch. The host owns every buffer; a plug-in must not keep
 * pointers into them past the call.
 */
#ifndef UNIPOINT_POLICY_PLUGIN_H_
#define UNIPOINT_POLICY_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define UNIPOINT_PLUGIN_ABI_VERSION 1u
#define UNIPOINT_OBS_SPEC_VERSION 1u
#define UNIPOINT_PLUGIN_ENTRY "unipoint_policy_plugin"

/* Field ids (bit i of UnipointPolicyPlugin.fields asks for field i). */
enum {
  UNIPOINT_OBS_PROPRIO_HISTORY = 0, /* [B, 5, 75] */
  UNIPOINT_OBS_COMMAND = 1,         /* [B, 3] */
  UNIPOINT_OBS_TOKENS = 2,          /* [B, N, 4], N = 400 */
  UNIPOINT_OBS_TOKEN_MASK = 3,      /* [B, N] */
  UNIPOINT_OBS_HEIGHT_MAP = 4,      /* [B, 17, 11] */
  UNIPOINT_OBS_DEPTH = 5,           /* [B, 2, 64, 88] */
  UNIPOINT_OBS_PRIVILEGED = 6,      /* [B, 282] */
  /* The host's gait clock (field 7, docs/observation.md) came after ABI 1 and is not carried:
   * its fields[] array has room for these seven. A process plug-in may ask for it. */
  UNIPOINT_OBS_FIELD_COUNT = 7
};

/* Return codes of act(). */
enum { UNIPOINT_PLUGIN_OK = 0, UNIPOINT_PLUGIN_ERROR = 1 };

typedef struct UnipointTensor {
  const float* data; /* NULL when the field was not requested */
  int32_t ndim;
  int64_t shape[4];
} UnipointTensor;

typedef struct UnipointObservation {
  uint32_t spec_version; /* UNIPOINT_OBS_SPEC_VERSION */
  int32_t batch;
  UnipointTensor fields[UNIPOINT_OBS_FIELD_COUNT]; /* indexed by field id */
} UnipointObservation;

typedef struct UnipointPolicyPlugin {
  uint32_t abi_version;      /* UNIPOINT_PLUGIN_ABI_VERSION */
  uint32_t struct_size;      /* sizeof(UnipointPolicyPlugin) */
  const char* name;          /* short name for logs and tables */
  uint32_t obs_spec_version; /* UNIPOINT_OBS_SPEC_VERSION it was written for */
  uint32_t fields;           /* bit mask of the observation fields it reads */
  int32_t num_tokens;        /* N it expects when it reads tokens (400), else 0 */
  int32_t action_dim;        /* 23 */

  /* Makes one instance for up to max_batch environments. `config` is the text after '?' in the
   * policy spec (may be ""). On failure returns NULL and writes a message into err. */
  void* (*create)(const char* config, int32_t max_batch, char* err, size_t err_len);
  /* Clears the state of the listed environments (recurrent policies); may be NULL. */
  void (*reset)(void* self, const int32_t* env_ids, int32_t count);
  /* Writes batch x action_dim floats into actions (room for `capacity` floats) and stores how
   * many it wrote in *written. Returns UNIPOINT_PLUGIN_OK, or an error code with a message in
   * err. */
  int32_t (*act)(void* self, const UnipointObservation* obs, float* actions, int64_t capacity,
                 int64_t* written, char* err, size_t err_len);
  void (*destroy)(void* self);
} UnipointPolicyPlugin;

typedef const UnipointPolicyPlugin* (*UnipointPolicyPluginEntry)(void);

#ifdef __cplusplus
}
#endif

#endif /* UNIPOINT_POLICY_PLUGIN_H_ */
