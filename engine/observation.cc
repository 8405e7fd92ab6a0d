#include "engine/observation.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace {

constexpr std::array<std::string_view, kNumObsFields> kFieldNames = {
    "proprio_history", "command",    "tokens",    "token_mask",
    "height_map",      "depth",      "privileged", "gait_clock"};

}  // namespace

std::string_view obs_field_name(ObsField f) {
  const auto i = static_cast<std::uint32_t>(f);
  if (i >= kFieldNames.size()) throw std::runtime_error("unknown observation field id");
  return kFieldNames[i];
}

ObsField obs_field_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kFieldNames.size(); ++i)
    if (kFieldNames[i] == name) return static_cast<ObsField>(i);
  throw std::runtime_error("unknown observation field '" + std::string(name) +
                           "': expected one of " + describe_fields(kAllObsFields));
}

std::string describe_fields(ObsFieldMask mask) {
  std::string out;
  for (int i = 0; i < kNumObsFields; ++i) {
    if (!(mask & (1u << i))) continue;
    if (!out.empty()) out += ", ";
    out += kFieldNames[i];
  }
  return out.empty() ? "(none)" : out;
}

void FloatTensor::resize(std::vector<std::int64_t> new_shape) {
  shape = std::move(new_shape);
  data.assign(static_cast<std::size_t>(numel()), 0.0f);
}

std::int64_t FloatTensor::numel() const {
  if (shape.empty()) return 0;
  std::int64_t n = 1;
  for (const std::int64_t d : shape) n *= d;
  return n;
}

std::int64_t FloatTensor::row_size() const {
  std::int64_t n = 1;
  for (std::size_t i = 1; i < shape.size(); ++i) n *= shape[i];
  return n;
}

std::span<float> FloatTensor::row(std::int64_t b) {
  const std::int64_t n = row_size();
  return {data.data() + b * n, static_cast<std::size_t>(n)};
}

std::span<const float> FloatTensor::row(std::int64_t b) const {
  const std::int64_t n = row_size();
  return {data.data() + b * n, static_cast<std::size_t>(n)};
}

std::string FloatTensor::shape_string() const {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  s << ']';
  return s.str();
}

FloatTensor& Observation::field(ObsField f) {
  return const_cast<FloatTensor&>(static_cast<const Observation*>(this)->field(f));
}

const FloatTensor& Observation::field(ObsField f) const {
  switch (f) {
    case ObsField::kProprioHistory: return proprio_history;
    case ObsField::kCommand: return command;
    case ObsField::kTokens: return tokens;
    case ObsField::kTokenMask: return token_mask;
    case ObsField::kHeightMap: return height_map;
    case ObsField::kDepth: return depth;
    case ObsField::kPrivileged: return privileged;
    case ObsField::kGaitClock: return gait_clock;
  }
  throw std::runtime_error("unknown observation field id");
}

std::vector<std::int64_t> expected_shape(ObsField f, int batch, int num_tokens) {
  const std::int64_t b = batch;
  switch (f) {
    case ObsField::kProprioHistory: return {b, kProprioHistory, kProprioDim};
    case ObsField::kCommand: return {b, kCommandDim};
    case ObsField::kTokens: return {b, num_tokens, kTokenDim};
    case ObsField::kTokenMask: return {b, num_tokens};
    case ObsField::kHeightMap: return {b, kHeightMapNx, kHeightMapNy};
    case ObsField::kDepth: return {b, kDepthCameras, kDepthHeight, kDepthWidth};
    case ObsField::kPrivileged: return {b, kPrivilegedDim};
    case ObsField::kGaitClock: return {b, kGaitClockDim};
  }
  throw std::runtime_error("unknown observation field id");
}

void Observation::allocate(int new_batch, ObsFieldMask mask, int n_tokens) {
  batch = new_batch;
  for (int i = 0; i < kNumObsFields; ++i) {
    const auto f = static_cast<ObsField>(i);
    if (mask & field_bit(f)) field(f).resize(expected_shape(f, batch, n_tokens));
  }
}

void Observation::validate(ObsFieldMask mask, int n_tokens) const {
  for (int i = 0; i < kNumObsFields; ++i) {
    const auto f = static_cast<ObsField>(i);
    if (!(mask & field_bit(f))) continue;
    const FloatTensor& t = field(f);
    FloatTensor want;
    want.shape = expected_shape(f, batch, n_tokens);
    if (t.shape != want.shape || static_cast<std::int64_t>(t.data.size()) != want.numel())
      throw std::runtime_error("observation field '" + std::string(obs_field_name(f)) +
                               "': expected " + want.shape_string() + ", got " +
                               t.shape_string() + " with " + std::to_string(t.data.size()) +
                               " floats");
  }
}

int Observation::num_tokens() const {
  return tokens.shape.size() == 3 ? static_cast<int>(tokens.shape[1]) : 0;
}

double gait_phase(double time_s) {
  const double cycles = time_s / kGaitPeriodS;
  return cycles - std::floor(cycles);
}

float token_frame_encoding(int frame_slot, int frames) {
  if (frames <= 1) return 1.0f;
  return static_cast<float>(frame_slot) / static_cast<float>(frames - 1);
}

}  // namespace unipoint
