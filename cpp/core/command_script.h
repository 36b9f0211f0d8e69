#pragma once
// The script log: each command as one readable Python line, the forms
//   scene.load('/data/bunny.off')                  # creates scene.object(1)
//   scene.add(of.decode_object('TriangleMesh', {'points': of.array(...), ...}, {}, name='tet'))
//   scene.object(1).name = 'tet'                   (every object property)
//   scene.object(1).set_array('points', of.array('float64', (4, 3), 'list', [...]))
//   scene.object(1).selection.vertices[:] = of.array('bool', (740,), 'ranges', [0, 10])
//   scene.object(1).update(of.Update.GEOMETRY)
//   scene.undo(scene.object(1))   scene.redo(...)   scene.backup(scene.object(1), 'change')
//   scene.remove(scene.object(1))   scene.clear()   scene.set_parent(scene.object(2), None)
//   scene.plugins.decimater.decimate(obj=scene.object(1), faces=2000)
//   scene.plugins['my-plug in'].f(...)             (names that are not identifiers)
// A trailing "# creates scene.object(N), ..." names the objects a command
// added. Each line is also valid Python that does the same through the
// package's API; scene.replay parses these forms (and only these) back
// into commands: it never runs the text.
#include <string>

#include "openflipper/core/command.h"

namespace of {

// summary: arrays of more than 16 values as <float64 (740, 3)> (the app's log), not a line replay reads.
std::string script_line(const Command& c, bool summary = false);
// A Python identifier that is no keyword (attribute and keyword-argument names).
bool is_python_identifier(const std::string& s);

}  // namespace of
