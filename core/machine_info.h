#pragma once
// One line describing the machine a result or a checkpoint came from, for manifests and
// training cards: "AMD EPYC 7B13, 2 cores, host ab12cd".

#include <string>

namespace unipoint {

std::string machine_description();

}  // namespace unipoint
