#pragma once
// NodeFactory: how a data type appears in the scene graph (the
// TypeHooks::node slot). build_scene_graph asks the factory of each
// visible object's type for its node; a type without one is not drawn
// (with one warning naming the type).
#include <memory>
#include "openflipper/scenegraph/object_node.h"

namespace of {

class NodeFactory {
public:
    virtual ~NodeFactory() = default;
    // The node drawing obj in the type's draw modes (see ObjectNode).
    virtual std::unique_ptr<ObjectNode> make_node(std::shared_ptr<const DataObject> obj, const TypeDrawModes& modes) const = 0;
};

// The factory of a node class constructed from (object, draw modes).
template <class Node>
class NodeFactoryFor final : public NodeFactory {
public:
    std::unique_ptr<ObjectNode> make_node(std::shared_ptr<const DataObject> obj, const TypeDrawModes& modes) const override {
        return std::make_unique<Node>(std::move(obj), modes);
    }
};

template <class Node>
std::shared_ptr<const NodeFactory> node_factory() {
    return std::make_shared<NodeFactoryFor<Node>>();
}

}  // namespace of
