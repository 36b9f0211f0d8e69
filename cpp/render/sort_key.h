#pragma once
// The 64-bit render-queue sort key (after bgfx/filament):
//
//   63    62 61         60 ........ 45 44 ......... 29 28 ....... 13 12 ..... 0
//  +--------+-----------+-------------+---------------+-------------+----------+
//  | layer  | translucent|  priority   | program / far | texture     | depth    |
//  +--------+-----------+-------------+---------------+-------------+----------+
//
// Opaque: program, then texture, then front-to-back depth (13 bits).
// Translucent: the program field holds the inverted depth (back to front)
// and the depth field the program, so blending order wins over switches.
#include <cstdint>

#include "openflipper/scenegraph/render_object.h"

namespace of::sort_key {

constexpr int kDepthShift = 0, kDepthBits = 13;
constexpr int kTextureShift = 13, kTextureBits = 16;
constexpr int kProgramShift = 29, kProgramBits = 16;
constexpr int kPriorityShift = 45, kPriorityBits = 16;
constexpr int kTranslucentShift = 61, kTranslucentBits = 1;
constexpr int kLayerShift = 62, kLayerBits = 2;

constexpr uint64_t mask(int shift, int bits) { return ((uint64_t(1) << bits) - 1) << shift; }
constexpr uint64_t kDepthMask = mask(kDepthShift, kDepthBits);
constexpr uint64_t kTextureMask = mask(kTextureShift, kTextureBits);
constexpr uint64_t kProgramMask = mask(kProgramShift, kProgramBits);
constexpr uint64_t kPriorityMask = mask(kPriorityShift, kPriorityBits);
constexpr uint64_t kTranslucentMask = mask(kTranslucentShift, kTranslucentBits);
constexpr uint64_t kLayerMask = mask(kLayerShift, kLayerBits);

static_assert((kDepthMask & kTextureMask) == 0 && (kTextureMask & kProgramMask) == 0 && (kProgramMask & kPriorityMask) == 0 &&
              (kPriorityMask & kTranslucentMask) == 0 && (kTranslucentMask & kLayerMask) == 0, "sort key fields overlap");
static_assert((kDepthMask | kTextureMask | kProgramMask | kPriorityMask | kTranslucentMask | kLayerMask) == ~uint64_t(0),
              "sort key fields must cover all 64 bits");
static_assert(kLayerShift + kLayerBits == 64, "layer must be the top field");

// depth01: view depth normalized to [0, 1] (0 nearest).
uint64_t make(const RenderObject& ro, float depth01);

}  // namespace of::sort_key
