#pragma once
// mxkit's public C++ API in one include (docs/api.md): the shared part (libraries.h) and every capability,
// each of which can also be included alone.

#include "mxkit/libraries.h"
#include "mxkit/bake.h"
#include "mxkit/diff.h"
#include "mxkit/eval.h"
#include "mxkit/flatten.h"
#include "mxkit/lint.h"
