// celldda: exact cell-aware ray traversal of VDB grids. The whole public interface.
#pragma once

#include "celldda/exact_dda.hpp"
#include "celldda/fast_dda.hpp"
#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/seed_dda.hpp"
#include "celldda/trace.hpp"
#include "celldda/validate.hpp"
