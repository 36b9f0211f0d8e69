#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_bvh/bvh_io.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/types/skeleton.h"

namespace of::io {

namespace {

void indent(OutputFile& out, size_t depth) {
    for (size_t i = 0; i < depth; ++i) out.put('\t');
}

void put_offset(OutputFile& out, size_t depth, const double* v) {
    indent(out, depth);
    out.put("OFFSET");
    for (int k = 0; k < 3; ++k) {
        out.put(' ');
        out.put_real(v[k]);
    }
    out.put('\n');
}

void put_joint_head(OutputFile& out, const SkeletonObject& s, size_t j, size_t depth) {
    indent(out, depth);
    out.put(s.parent(j) < 0 ? "ROOT " : "JOINT ");
    out.put(s.joint_name(j));
    out.put('\n');
    indent(out, depth);
    out.put("{\n");
    put_offset(out, depth + 1, s.offsets_data() + 3 * j);
    indent(out, depth + 1);
    out.put("CHANNELS ");
    const size_t first = s.channel_offsets()[j], last = s.channel_offsets()[j + 1];
    out.put_int(int64_t(last - first));
    for (size_t c = first; c < last; ++c) {
        out.put(' ');
        out.put(channel_name(s.channels()[c]));
    }
    out.put('\n');
}

void put_joint_tail(OutputFile& out, const SkeletonObject& s, size_t j, size_t depth) {
    if (s.has_end_site(j)) {
        indent(out, depth + 1);
        out.put("End Site\n");
        indent(out, depth + 1);
        out.put("{\n");
        put_offset(out, depth + 2, s.end_sites_data() + 3 * j);
        indent(out, depth + 1);
        out.put("}\n");
    }
    indent(out, depth);
    out.put("}\n");
}

// Writes the hierarchy depth first (without recursion: chains may be long)
// and returns the joints in the order written, which is the order a reader
// gives them and so the order of the motion rows' channels.
std::vector<size_t> put_hierarchy(OutputFile& out, const SkeletonObject& s) {
    std::vector<std::vector<size_t>> children(s.n_joints());
    for (size_t j = 0; j < s.n_joints(); ++j)
        if (s.parent(j) >= 0) children[size_t(s.parent(j))].push_back(j);
    std::vector<size_t> order;
    struct Open {
        size_t joint, next_child;
    };
    std::vector<Open> stack;
    for (size_t root = 0; root < s.n_joints(); ++root) {
        if (s.parent(root) >= 0) continue;
        put_joint_head(out, s, root, 0);
        order.push_back(root);
        stack.push_back({root, 0});
        while (!stack.empty()) {
            Open& top = stack.back();
            if (top.next_child < children[top.joint].size()) {
                const size_t c = children[top.joint][top.next_child++];
                put_joint_head(out, s, c, stack.size());
                order.push_back(c);
                stack.push_back({c, 0});
            } else {
                put_joint_tail(out, s, top.joint, stack.size() - 1);
                stack.pop_back();
            }
        }
    }
    return order;
}

}  // namespace

void write_bvh(const DataObject& obj, const std::string& path, const FileOptions&) {
    const SkeletonObject* s = as_skeleton(&obj);
    if (!s) throw InvalidInput("cannot write a " + obj.type_name() + " as BVH (skeletons only)");
    if (s->n_joints() == 0) throw InvalidInput("cannot write skeleton '" + s->name() + "' as BVH: it has no joints");
    for (const std::string& name : s->joint_names())
        if (name.find_first_of("{}") != std::string::npos || name.front() == ' ' || name.back() == ' ')
            throw InvalidInput("cannot write joint name '" + name + "' in BVH (braces or blanks at its ends)");
    const Animation* a = nullptr;
    std::string chosen = s->pose().animation;
    if (chosen.empty() && !s->animations().empty()) chosen = s->animations().front().first;
    if (!chosen.empty()) a = s->animation(chosen);
    if (s->animations().size() > 1)
        log().warning("file_bvh", path + ": BVH holds one animation; writing '" + chosen + "' of " +
                                      std::to_string(s->animations().size()));

    OutputFile out(path);
    out.put("HIERARCHY\n");
    const std::vector<size_t> order = put_hierarchy(out, *s);
    const size_t channels = s->n_channels(), frames = a ? a->n_frames(channels) : 0;
    out.put("MOTION\nFrames: ");
    out.put_int(int64_t(frames));
    out.put("\nFrame Time: ");
    out.put_real(a ? a->frame_time : 1.0 / 30.0);
    out.put('\n');
    for (size_t f = 0; f < frames; ++f) {
        const double* row = a->values().data() + f * channels;
        bool first = true;
        for (size_t j : order)
            for (size_t c = s->channel_offsets()[j]; c < s->channel_offsets()[j + 1]; ++c) {
                if (!first) out.put(' ');
                first = false;
                out.put_real(row[c]);
            }
        out.put('\n');
    }
    out.close();
}

}  // namespace of::io
