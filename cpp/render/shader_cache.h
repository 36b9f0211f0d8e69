#pragma once
// ShaderCache: compiles each distinct (description, modifiers) once per backend.
#include <map>
#include <string>

#include "openflipper/render/backend.h"

namespace of {

class ShaderCache {
public:
    explicit ShaderCache(Backend& backend) : backend_(backend) {}
    ProgramHandle get(const ShaderDesc& desc);                     // generates + compiles on first use
    ProgramHandle get_custom(const std::string& key, const std::string& vs, const std::string& fs);
    size_t size() const { return programs_.size(); }
    uint64_t compiled() const { return compiled_; }                // programs compiled by this cache

private:
    Backend& backend_;
    std::map<std::string, ProgramHandle> programs_;
    uint64_t compiled_ = 0;
};

}  // namespace of
