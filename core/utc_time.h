#pragma once
// The wall clock as ISO 8601 UTC ("2026-12-24T05:09:55Z"), for manifests, checkpoints and
// training cards: one format everywhere a result says when it was made.

#include <string>

namespace unipoint {

std::string utc_now_iso8601();

}  // namespace unipoint
