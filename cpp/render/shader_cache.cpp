#include "openflipper/render/shader_cache.h"

#include "openflipper/render/shader_gen.h"

namespace of {

ProgramHandle ShaderCache::get(const ShaderDesc& desc) {
    std::string key = desc.key();
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    ShaderSources s = generate_shader(desc);
    ProgramHandle p = backend_.create_program(s.vertex, s.fragment);
    ++compiled_;
    programs_[key] = p;
    return p;
}

ProgramHandle ShaderCache::get_custom(const std::string& key, const std::string& vs, const std::string& fs) {
    auto it = programs_.find("custom:" + key);
    if (it != programs_.end()) return it->second;
    ProgramHandle p = backend_.create_program(vs, fs);
    ++compiled_;
    programs_["custom:" + key] = p;
    return p;
}

}  // namespace of
