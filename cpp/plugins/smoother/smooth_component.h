#pragma once
// Which part of a smoothing step's displacement is applied (the plug-in's
// `component` parameter), shared by the C0/C1 and the C2 kernels.

namespace of::smooth {

enum class Component { Tangential, Normal, Both };

}  // namespace of::smooth
