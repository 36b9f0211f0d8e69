#pragma once
// LoadedGroup: what a file reader returns for a file that holds several
// objects (a Bezier patch file, a JSON file of several splines): a Group
// whose members Scene::load adds, in order, as the group's children.
#include <memory>
#include <vector>

#include "openflipper/core/data_object.h"

namespace of {

class LoadedGroup : public GroupObject {
public:
    std::vector<std::unique_ptr<DataObject>> members;
};

}  // namespace of
