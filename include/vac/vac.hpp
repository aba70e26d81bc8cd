// SPDX-License-Identifier: MIT
// Umbrella header of the libvac SDK.
#pragma once

#include "vac/animation.hpp"
#include "vac/builder.hpp"
#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/query.hpp"
#include "vac/read.hpp"
#include "vac/render.hpp"
#include "vac/types.hpp"
#include "vac/validate.hpp"
#include "vac/version.hpp"
#include "vac/xml.hpp"
