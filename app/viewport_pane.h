#pragma once
// ViewportPane: one viewport of the window as its own widget, a
// QOpenGLWidget in the split views' QSplitters. All panes share one GL
// context group with the view's render context (ViewportWidget's): the view
// renders every viewport into its target there, and a pane copies its
// viewport's part of the target's color texture into itself, then paints
// its overlays (selection tool, frame, label). Input is not handled here:
// it goes on to ViewportWidget, which knows every pane's place.
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>

namespace ofapp {

class ViewportWidget;

class ViewportPane : public QOpenGLWidget, protected QOpenGLExtraFunctions {
    Q_OBJECT
public:
    ViewportPane(ViewportWidget& owner, int index, QWidget* parent = nullptr);
    ~ViewportPane() override;
    int index() const { return index_; }

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;

private:
    ViewportWidget& owner_;
    int index_;
    unsigned fbo_ = 0;  // this context's framebuffer over the shared color texture
};

}  // namespace ofapp
