#include <cmath>
#include <set>
#include <string_view>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_bvh/bvh_io.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_encoding.h"
#include "openflipper/types/skeleton.h"

namespace of::io {

namespace {

bool same_word(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

std::string printable(std::string_view s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    return "'" + out + "'";
}

class BvhParser {
public:
    BvhParser(const std::string& path, const char* begin, const char* end) : path_(path), begin_(begin), p_(begin), end_(end) {}

    std::unique_ptr<SkeletonObject> parse() {
        std::string_view t = token();
        if (!same_word(t, "HIERARCHY"))
            fail(at_, "not a BVH file: expected HIERARCHY, found " + (t.empty() ? std::string("end of file") : printable(t)));
        parse_hierarchy();
        Animation motion = parse_motion();
        auto skel = std::make_unique<SkeletonObject>();
        skel->set_joints(joints_);
        skel->set_animation(kBvhAnimation, std::move(motion));
        return skel;
    }

private:
    // An open block: a joint's, or (joint < 0 ... end_site) its End Site's.
    struct Block {
        int joint;
        bool end_site;
        const char* opened;
        bool has_offset = false, has_channels = false;
        int64_t channel_count = 0;
    };

    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(path_, begin_, at, what); }
    size_t line_of(const char* at) const { return line_number(begin_, at); }

    // The next blank-delimited token (newlines count as blanks); empty at the end.
    std::string_view token() {
        p_ = skip_space(p_, end_);
        at_ = p_;
        while (p_ < end_ && !is_space(*p_)) ++p_;
        return {at_, size_t(p_ - at_)};
    }
    // The rest of the current line, trimmed.
    std::string_view rest_of_line() {
        p_ = skip_blanks(p_, end_);
        at_ = p_;
        const char* e = p_;
        while (e < end_ && *e != '\n') ++e;
        p_ = e;
        while (e > at_ && is_space(e[-1])) --e;
        return {at_, size_t(e - at_)};
    }
    double number(const char* what) {
        std::string_view t = token();
        double v = 0;
        const char* q = t.empty() ? nullptr : parse_real(t.data(), t.data() + t.size(), v);
        if (q != t.data() + t.size() || !std::isfinite(v))
            fail(at_, std::string(what) + ": expected a finite number, found " + (t.empty() ? std::string("end of file") : printable(t)));
        return v;
    }
    std::string block_name(const Block& b) const {
        return (b.end_site ? "the End Site of joint '" : "joint '") + joints_[size_t(b.joint)].name + "' (opened on line " +
               std::to_string(line_of(b.opened)) + ")";
    }

    void open_joint(int parent) {
        const char* keyword = at_;
        std::string_view name = rest_of_line();
        bool brace = !name.empty() && name.back() == '{';  // "JOINT Hips {"
        if (brace) {
            name.remove_suffix(1);
            while (!name.empty() && is_blank(name.back())) name.remove_suffix(1);
        }
        if (name.empty()) fail(keyword, "a joint needs a name");
        if (!brace) {
            std::string_view t = token();
            if (t != "{")
                fail(at_, "expected '{' after joint '" + std::string(name) + "', found " +
                              (t.empty() ? std::string("end of file") : printable(t)));
        }
        Joint j;
        j.name = std::string(name);
        j.parent = parent;
        joints_.push_back(std::move(j));
        stack_.push_back({int(joints_.size()) - 1, false, keyword});
    }

    void parse_channels(Block& b) {
        const char* keyword = at_;
        if (b.has_channels) fail(keyword, "a second CHANNELS in " + block_name(b));
        b.has_channels = true;
        std::string_view t = token();
        int64_t n = -1;
        const char* q = t.empty() ? nullptr : parse_int(t.data(), t.data() + t.size(), n);
        if (q != t.data() + t.size() || n < 0) fail(at_, "CHANNELS needs a count (an integer >= 0), found " + printable(t));
        b.channel_count = n;
        std::vector<Channel>& out = joints_[size_t(b.joint)].channels;
        for (int64_t i = 0; i < n; ++i) {
            t = token();
            auto c = parse_channel(std::string(t));
            if (c) {
                out.push_back(*c);
                continue;
            }
            for (std::string_view kw : {"JOINT", "End", "}", "OFFSET", "CHANNELS", "MOTION", "ROOT"})
                if (t.empty() || same_word(t, kw))
                    fail(keyword, "CHANNELS " + std::to_string(n) + " lists " + std::to_string(i) + " channel names");
            fail(at_, "unknown channel name " + printable(t) +
                          " (BVH channels: Xposition Yposition Zposition Xrotation Yrotation Zrotation)");
        }
        if (b.end_site && n > 0) fail(keyword, "an End Site has no channels");
    }

    void parse_offset(Block& b) {
        const char* keyword = at_;
        if (b.has_offset) fail(keyword, "a second OFFSET in " + block_name(b));
        b.has_offset = true;
        std::array<double, 3> v;
        for (double& x : v) x = number("OFFSET");
        Joint& j = joints_[size_t(b.joint)];
        if (b.end_site) j.end_site = v;
        else j.offset = v;
    }

    void parse_hierarchy() {
        for (;;) {
            std::string_view t = token();
            if (stack_.empty()) {
                if (same_word(t, "ROOT")) open_joint(-1);
                else if (same_word(t, "MOTION")) break;
                else if (t == "}") fail(at_, "'}' without a matching '{'");
                else if (t.empty()) fail(at_, "the file ends without a MOTION section");
                else fail(at_, "expected ROOT or MOTION, found " + printable(t));
                continue;
            }
            Block& b = stack_.back();
            if (t.empty()) fail(at_, "the file ends inside " + block_name(b) + ": a '}' is missing");
            if (same_word(t, "OFFSET")) {
                parse_offset(b);
            } else if (same_word(t, "CHANNELS")) {
                parse_channels(b);
            } else if (same_word(t, "JOINT") && !b.end_site) {
                open_joint(b.joint);
            } else if (same_word(t, "End") && !b.end_site) {
                const char* keyword = at_;
                if (!same_word(token(), "Site")) fail(keyword, "expected 'End Site'");
                if (joints_[size_t(b.joint)].end_site) fail(keyword, "a second End Site in " + block_name(b));
                if (token() != "{") fail(at_, "expected '{' after End Site, found " + printable({at_, size_t(p_ - at_)}));
                joints_[size_t(b.joint)].end_site = std::array<double, 3>{0, 0, 0};
                stack_.push_back({b.joint, true, keyword});
            } else if (t == "}") {
                if (!b.has_offset) {
                    log().warning("file_bvh", path_ + ":line " + std::to_string(line_of(at_)) + ": " + block_name(b) +
                                                  " has no OFFSET; using 0 0 0");
                }
                stack_.pop_back();
            } else if (b.has_channels && parse_channel(std::string(t))) {
                fail(at_, "more channel names than 'CHANNELS " + std::to_string(b.channel_count) + "' says (" + printable(t) + ")");
            } else if (same_word(t, "MOTION") || same_word(t, "ROOT")) {
                fail(at_, std::string(t) + " inside " + block_name(b) + ": a '}' is missing");
            } else {
                fail(at_, "unexpected " + printable(t) + " in " + block_name(b));
            }
        }
        if (joints_.empty()) fail(at_, "the HIERARCHY has no ROOT joint");
        std::set<std::string> seen;
        for (const Joint& j : joints_)
            if (!seen.insert(j.name).second)
                log().warning("file_bvh", path_ + ": joint name '" + j.name + "' is used more than once (lookups by name find the first)");
        for (const Joint& j : joints_) channels_ += j.channels.size();
    }

    // A "Key: value" line of the motion header; returns the value text.
    std::string_view header_line(std::string_view key) {
        std::string_view line = rest_of_line();
        while (line.empty() && p_ < end_) ++p_, line = rest_of_line();
        const char* start = at_;
        const size_t colon = line.find(':');
        std::string_view k = line.substr(0, colon == std::string_view::npos ? line.size() : colon);
        while (!k.empty() && is_blank(k.back())) k.remove_suffix(1);
        // "Frame Time" may have several blanks inside.
        std::string squeezed;
        for (char c : k)
            if (!is_blank(c) || (!squeezed.empty() && squeezed.back() != ' ')) squeezed += is_blank(c) ? ' ' : c;
        if (colon == std::string_view::npos || !same_word(squeezed, key))
            fail(start, "expected '" + std::string(key) + ":', found " + (line.empty() ? std::string("end of file") : printable(line)));
        std::string_view v = line.substr(colon + 1);
        while (!v.empty() && is_blank(v.front())) v.remove_prefix(1);
        at_ = start + (v.data() - line.data());
        return v;
    }

    Animation parse_motion() {
        std::string_view v = header_line("Frames");
        int64_t declared = -1;
        if (v.empty() || parse_int(v.data(), v.data() + v.size(), declared) != v.data() + v.size() || declared < 0)
            fail(at_, "Frames: needs a count (an integer >= 0), found " + printable(v));
        v = header_line("Frame Time");
        double frame_time = 0;
        if (v.empty() || parse_real(v.data(), v.data() + v.size(), frame_time) != v.data() + v.size() || !std::isfinite(frame_time))
            fail(at_, "Frame Time: needs a number, found " + printable(v));
        if (frame_time < 0) fail(at_, "negative frame time " + std::string(v));
        if (frame_time == 0) fail(at_, "the frame time must be positive, found " + std::string(v));

        std::vector<double> values;
        // Each value takes at least two bytes: the file bounds what a wrong count may reserve.
        values.reserve(std::min(size_t(declared) * channels_, size_t(end_ - p_) / 2 + 1));
        size_t frames = 0;
        while (p_ < end_) {
            ++p_;  // past the previous line's end
            const char* line = p_;
            size_t count = 0;
            for (;;) {
                p_ = skip_blanks(p_, end_);
                if (p_ >= end_ || *p_ == '\n') break;
                double x;
                const char* q = parse_real(p_, end_, x);
                if (!q || !std::isfinite(x)) fail(p_, "frame " + std::to_string(frames) + ": " + quote_token(p_, end_) + " is not a finite number");
                if (count < channels_) values.push_back(x);
                ++count;
                p_ = q;
            }
            if (count == 0) continue;  // a blank line
            if (count != channels_)
                fail(line, "frame " + std::to_string(frames) + " has " + std::to_string(count) + " values, the hierarchy has " +
                               std::to_string(channels_) + " channels");
            ++frames;
        }
        if (int64_t(frames) != declared)
            log().warning("file_bvh", path_ + ": 'Frames: " + std::to_string(declared) + "' but the file has " +
                                          std::to_string(frames) + " frame lines; keeping " + std::to_string(frames));
        return Animation(frame_time, std::move(values));
    }

    const std::string& path_;
    const char* begin_;
    const char* p_;
    const char* end_;
    const char* at_ = nullptr;  // start of the last token or line read
    std::vector<Joint> joints_;
    std::vector<Block> stack_;
    size_t channels_ = 0;
};

}  // namespace

std::unique_ptr<DataObject> read_bvh(const std::string& path, const FileOptions&) {
    InputFile file(path);
    const size_t skip = check_text_encoding(path, file.data(), file.size());
    return BvhParser(path, file.data() + skip, file.end()).parse();
}

}  // namespace of::io
