"""Python post-processor written with moderngl on the current GL context.

Implements "PostProcessor" (OpenGL 3.3 core): converts a viewport to
luminance. Shows how a Python plug-in wraps the renderer's color texture
and output framebuffer (GL names) with moderngl.
"""
from __future__ import annotations

import openflipper as of
from openflipper import _core

_VS = """#version 330 core
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
"""
_FS = """#version 330 core
uniform sampler2D u_color;
out vec4 frag_color;
void main() {
    vec4 c = texelFetch(u_color, ivec2(gl_FragCoord.xy), 0);
    float l = dot(c.rgb, vec3(0.299, 0.587, 0.114));
    frag_color = vec4(vec3(l), c.a);
}
"""


class GrayscalePostProcessor(of.Plugin):
    name = "postproc_grayscale"
    description = "Grayscale post-processor (moderngl)"
    interfaces = ("PostProcessor",)

    def init(self) -> None:
        self._ctx = None
        self._prog = None
        self._vao = None
        if hasattr(_core, "register_post_processor"):
            _core.register_post_processor("grayscale", self.process)

    def shutdown(self) -> None:
        if hasattr(_core, "unregister_post_processor"):
            _core.unregister_post_processor("grayscale")

    def process(self, info: dict) -> None:
        import moderngl

        from openflipper.gl_context import current_context

        if self._ctx is None:
            self._ctx = current_context()
            self._prog = self._ctx.program(vertex_shader=_VS, fragment_shader=_FS)
            self._vao = self._ctx.vertex_array(self._prog, [])
        ctx = self._ctx
        x, y, w, h = info["gl_viewport"]
        tex = ctx.external_texture(info["color_texture"], (x + w, y + h), 4, 0, "f1")
        fbo = ctx.detect_framebuffer(info["framebuffer"])
        fbo.use()
        fbo.viewport = (x, y, w, h)
        tex.use(0)
        self._prog["u_color"] = 0
        ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
        self._vao.render(moderngl.TRIANGLES, vertices=3)
