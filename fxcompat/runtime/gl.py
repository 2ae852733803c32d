"""The OpenGL entry points moderngl does not wrap, called directly on the context it made current.

moderngl has no stencil state, blend colour, per-target colour masks, point fill mode, sampler
address modes beyond repeat/clamp, lod bias, depth-stencil buffers, or mip levels made without
generating them. Those few calls are looked up once through EGL's `eglGetProcAddress` (the
same loader moderngl's EGL backend uses) and called through ctypes; everything else stays
moderngl's.
"""

from __future__ import annotations

import ctypes
import functools
from typing import Any

from fxcompat.diagnostics import Code, FxError

_U, _I, _F, _P = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_void_p
_UB = ctypes.c_ubyte

# name -> argument types (every function here returns void, or a value we do not read).
_FUNCTIONS: dict[str, tuple[Any, ...]] = {
    "glActiveTexture": (_U,),
    "glBindTexture": (_U, _U),
    "glTexImage2D": (_U, _I, _I, _I, _I, _I, _U, _U, _P),
    "glTexImage3D": (_U, _I, _I, _I, _I, _I, _I, _U, _U, _P),
    "glTexParameteri": (_U, _U, _I),
    "glSamplerParameteri": (_U, _U, _I),
    "glSamplerParameterf": (_U, _U, _F),
    "glEnable": (_U,),
    "glDisable": (_U,),
    "glStencilFuncSeparate": (_U, _U, _I, _U),
    "glStencilOpSeparate": (_U, _U, _U, _U),
    "glStencilMaskSeparate": (_U, _U),
    "glClearStencil": (_I,),
    "glClear": (_U,),
    "glBlendColor": (_F, _F, _F, _F),
    "glColorMaski": (_U, _UB, _UB, _UB, _UB),
    "glDepthMask": (_UB,),
    "glPolygonMode": (_U, _U),
    "glProvokingVertex": (_U,),
    "glGenRenderbuffers": (_I, _P),
    "glDeleteRenderbuffers": (_I, _P),
    "glBindRenderbuffer": (_U, _U),
    "glRenderbufferStorageMultisample": (_U, _I, _U, _I, _I),
    "glGenFramebuffers": (_I, _P),
    "glDeleteFramebuffers": (_I, _P),
    "glBindFramebuffer": (_U, _U),
    "glFramebufferRenderbuffer": (_U, _U, _U, _U),
    "glFramebufferTexture2D": (_U, _U, _U, _U, _I),
    "glDrawBuffers": (_I, _P),
}


class GL:
    """Attribute access to the functions in `_FUNCTIONS`: `gl().glEnable(GL_STENCIL_TEST)`."""

    def __init__(self) -> None:
        try:
            egl = ctypes.CDLL("libEGL.so.1")
        except OSError as exc:
            raise FxError.at(Code.DRIVER, f"cannot load libEGL for OpenGL calls ({exc})") from None
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        for name, arguments in _FUNCTIONS.items():
            address = egl.eglGetProcAddress(name.encode())
            if not address:
                raise FxError.at(Code.DRIVER, f"the OpenGL driver has no {name}")
            setattr(self, name, ctypes.CFUNCTYPE(None, *arguments)(address))

    def __getattr__(self, name: str) -> Any:  # only reached for names not in _FUNCTIONS
        raise AttributeError(f"{name} is not one of the GL functions fxcompat loads")


@functools.cache
def gl() -> GL:
    """The GL functions, looked up on first use (a context must be current by then)."""
    return GL()


def gen_name(generate: Any) -> int:
    """One new GL object name from a glGen* function."""
    name = ctypes.c_uint(0)
    generate(1, ctypes.byref(name))
    return int(name.value)


def delete_name(delete: Any, name: int) -> None:
    handle = ctypes.c_uint(name)
    delete(1, ctypes.byref(handle))
