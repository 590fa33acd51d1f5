// SPDX-License-Identifier: Apache-2.0
// The version msum --version prints (CMake may define MSUM_VERSION from the project version).
#pragma once

#ifndef MSUM_VERSION
#define MSUM_VERSION "0.1.0"
#endif
