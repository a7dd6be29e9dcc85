#pragma once
// The JSON document class of summary.json, kept under this name for the code
// that includes it: see common/json.h (nlohmann/json underneath).

#include "common/json.h"
