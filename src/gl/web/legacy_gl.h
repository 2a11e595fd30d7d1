// The browser's legacy OpenGL. WebGL 2 has no fixed-function pipeline, and
// Emscripten's LEGACY_GL_EMULATION lacks or gets wrong what the labs use (display lists,
// glPushAttrib, glDrawPixels, double vertices, point lights, materials, wide lines, quads), so on
// the web gl/gl.h includes this header after <GL/gl.h>: each legacy entry point the labs call is
// renamed to a shim here (legacy_gl.cpp) that keeps GL's state — matrix stacks, current vertex
// attributes, client arrays, lights and materials, the attribute stacks — and draws through one
// small fixed-function shader of ours (fixed_function_program.cpp). The lab code is unchanged and
// still reads glRotatef, glLightfv, glDrawPixels …; the desktop build never sees this file.
// Inside a display list the state calls are recorded and run again at glCallList, as GL does
// (WebGL's own glBlendFunc, glDepthFunc, glClear … too: they are renamed for that alone).
// Calls not renamed here (glStencilOp, glTexParameteri …) are WebGL's own.
#pragma once

#ifdef __EMSCRIPTEN__

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

// clang-format off
#define CGLAB_WEB_GL_SHIMS(X) \
  X(void, glEnable, (GLenum cap), (cap)) \
  X(void, glDisable, (GLenum cap), (cap)) \
  X(GLboolean, glIsEnabled, (GLenum cap), (cap)) \
  X(void, glBegin, (GLenum mode), (mode)) \
  X(void, glEnd, (), ()) \
  X(void, glVertex2d, (GLdouble x, GLdouble y), (x, y)) \
  X(void, glVertex2f, (GLfloat x, GLfloat y), (x, y)) \
  X(void, glVertex2i, (GLint x, GLint y), (x, y)) \
  X(void, glVertex3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z)) \
  X(void, glVertex3f, (GLfloat x, GLfloat y, GLfloat z), (x, y, z)) \
  X(void, glVertex3fv, (const GLfloat* v), (v)) \
  X(void, glVertex3dv, (const GLdouble* v), (v)) \
  X(void, glColor3f, (GLfloat r, GLfloat g, GLfloat b), (r, g, b)) \
  X(void, glColor4f, (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a)) \
  X(void, glColor3ub, (GLubyte r, GLubyte g, GLubyte b), (r, g, b)) \
  X(void, glColor4ub, (GLubyte r, GLubyte g, GLubyte b, GLubyte a), (r, g, b, a)) \
  X(void, glColor3fv, (const GLfloat* v), (v)) \
  X(void, glColor4fv, (const GLfloat* v), (v)) \
  X(void, glNormal3f, (GLfloat x, GLfloat y, GLfloat z), (x, y, z)) \
  X(void, glNormal3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z)) \
  X(void, glTexCoord2f, (GLfloat s, GLfloat t), (s, t)) \
  X(void, glTexCoord2d, (GLdouble s, GLdouble t), (s, t)) \
  X(void, glMatrixMode, (GLenum mode), (mode)) \
  X(void, glLoadIdentity, (), ()) \
  X(void, glPushMatrix, (), ()) \
  X(void, glPopMatrix, (), ()) \
  X(void, glLoadMatrixf, (const GLfloat* m), (m)) \
  X(void, glLoadMatrixd, (const GLdouble* m), (m)) \
  X(void, glMultMatrixf, (const GLfloat* m), (m)) \
  X(void, glMultMatrixd, (const GLdouble* m), (m)) \
  X(void, glFrustum, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f), (l, r, b, t, n, f)) \
  X(void, glOrtho, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f), (l, r, b, t, n, f)) \
  X(void, glTranslatef, (GLfloat x, GLfloat y, GLfloat z), (x, y, z)) \
  X(void, glTranslated, (GLdouble x, GLdouble y, GLdouble z), (x, y, z)) \
  X(void, glRotatef, (GLfloat angle, GLfloat x, GLfloat y, GLfloat z), (angle, x, y, z)) \
  X(void, glRotated, (GLdouble angle, GLdouble x, GLdouble y, GLdouble z), (angle, x, y, z)) \
  X(void, glScalef, (GLfloat x, GLfloat y, GLfloat z), (x, y, z)) \
  X(void, glScaled, (GLdouble x, GLdouble y, GLdouble z), (x, y, z)) \
  X(void, glGetFloatv, (GLenum name, GLfloat* out), (name, out)) \
  X(void, glGetDoublev, (GLenum name, GLdouble* out), (name, out)) \
  X(void, glClipPlane, (GLenum plane, const GLdouble* equation), (plane, equation)) \
  X(void, glLightfv, (GLenum light, GLenum name, const GLfloat* v), (light, name, v)) \
  X(void, glLightf, (GLenum light, GLenum name, GLfloat v), (light, name, v)) \
  X(void, glLightModelfv, (GLenum name, const GLfloat* v), (name, v)) \
  X(void, glLightModeli, (GLenum name, GLint v), (name, v)) \
  X(void, glMaterialfv, (GLenum face, GLenum name, const GLfloat* v), (face, name, v)) \
  X(void, glMaterialf, (GLenum face, GLenum name, GLfloat v), (face, name, v)) \
  X(void, glColorMaterial, (GLenum face, GLenum mode), (face, mode)) \
  X(void, glShadeModel, (GLenum mode), (mode)) \
  X(void, glTexEnvi, (GLenum target, GLenum name, GLint v), (target, name, v)) \
  X(void, glPointSize, (GLfloat size), (size)) \
  X(void, glLineWidth, (GLfloat width), (width)) \
  X(void, glEnableClientState, (GLenum array), (array)) \
  X(void, glDisableClientState, (GLenum array), (array)) \
  X(void, glVertexPointer, (GLint size, GLenum type, GLsizei stride, const void* p), (size, type, stride, p)) \
  X(void, glNormalPointer, (GLenum type, GLsizei stride, const void* p), (type, stride, p)) \
  X(void, glColorPointer, (GLint size, GLenum type, GLsizei stride, const void* p), (size, type, stride, p)) \
  X(void, glTexCoordPointer, (GLint size, GLenum type, GLsizei stride, const void* p), (size, type, stride, p)) \
  X(void, glDrawArrays, (GLenum mode, GLint first, GLsizei count), (mode, first, count)) \
  X(void, glDrawElements, (GLenum mode, GLsizei count, GLenum type, const void* indices), (mode, count, type, indices)) \
  X(void, glPushAttrib, (GLbitfield mask), (mask)) \
  X(void, glPopAttrib, (), ()) \
  X(void, glPushClientAttrib, (GLbitfield mask), (mask)) \
  X(void, glPopClientAttrib, (), ()) \
  X(GLuint, glGenLists, (GLsizei range), (range)) \
  X(void, glNewList, (GLuint list, GLenum mode), (list, mode)) \
  X(void, glEndList, (), ()) \
  X(void, glCallList, (GLuint list), (list)) \
  X(void, glDeleteLists, (GLuint list, GLsizei range), (list, range)) \
  X(void, glWindowPos2i, (GLint x, GLint y), (x, y)) \
  X(void, glRasterPos2i, (GLint x, GLint y), (x, y)) \
  X(void, glPixelZoom, (GLfloat x, GLfloat y), (x, y)) \
  X(void, glDrawPixels, (GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels), (width, height, format, type, pixels)) \
  X(void, glReadPixels, (GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, void* pixels), (x, y, width, height, format, type, pixels)) \
  X(void, glBindTexture, (GLenum target, GLuint texture), (target, texture)) \
  X(void, glTexImage2D, (GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void* pixels), (target, level, internal_format, width, height, border, format, type, pixels)) \
  X(void, glBindBuffer, (GLenum target, GLuint buffer), (target, buffer)) \
  X(void, glBufferData, (GLenum target, GLsizeiptr size, const void* data, GLenum usage), (target, size, data, usage)) \
  X(void, glBufferSubData, (GLenum target, GLintptr offset, GLsizeiptr size, const void* data), (target, offset, size, data)) \
  X(void, glDeleteBuffers, (GLsizei n, const GLuint* buffers), (n, buffers)) \
  X(void, glDepthRange, (GLdouble n, GLdouble f), (n, f)) \
  X(void, glPushDebugGroup, (GLenum source, GLuint id, GLsizei length, const GLchar* message), (source, id, length, message)) \
  X(void, glBlendFunc, (GLenum source, GLenum destination), (source, destination)) \
  X(void, glDepthFunc, (GLenum function), (function)) \
  X(void, glDepthMask, (GLboolean flag), (flag)) \
  X(void, glCullFace, (GLenum face), (face)) \
  X(void, glFrontFace, (GLenum mode), (mode)) \
  X(void, glColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a), (r, g, b, a)) \
  X(void, glPolygonOffset, (GLfloat factor, GLfloat units), (factor, units)) \
  X(void, glClear, (GLbitfield mask), (mask)) \
  X(void, glClearColor, (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a)) \
  X(void, glPopDebugGroup, (), ())
// clang-format on

#define CGLAB_WEB_GL_DECLARE(result, name, parameters, arguments) result cglab_web_##name parameters;
CGLAB_WEB_GL_SHIMS(CGLAB_WEB_GL_DECLARE)
#undef CGLAB_WEB_GL_DECLARE

// Every renamed call goes to its shim; legacy_gl.cpp itself defines CGLAB_WEB_GL_IMPLEMENTATION
// and calls WebGL by the plain names.
#ifndef CGLAB_WEB_GL_IMPLEMENTATION
#define glEnable cglab_web_glEnable
#define glDisable cglab_web_glDisable
#define glIsEnabled cglab_web_glIsEnabled
#define glBegin cglab_web_glBegin
#define glEnd cglab_web_glEnd
#define glVertex2d cglab_web_glVertex2d
#define glVertex2f cglab_web_glVertex2f
#define glVertex2i cglab_web_glVertex2i
#define glVertex3d cglab_web_glVertex3d
#define glVertex3f cglab_web_glVertex3f
#define glVertex3fv cglab_web_glVertex3fv
#define glVertex3dv cglab_web_glVertex3dv
#define glColor3f cglab_web_glColor3f
#define glColor4f cglab_web_glColor4f
#define glColor3ub cglab_web_glColor3ub
#define glColor4ub cglab_web_glColor4ub
#define glColor3fv cglab_web_glColor3fv
#define glColor4fv cglab_web_glColor4fv
#define glNormal3f cglab_web_glNormal3f
#define glNormal3d cglab_web_glNormal3d
#define glTexCoord2f cglab_web_glTexCoord2f
#define glTexCoord2d cglab_web_glTexCoord2d
#define glMatrixMode cglab_web_glMatrixMode
#define glLoadIdentity cglab_web_glLoadIdentity
#define glPushMatrix cglab_web_glPushMatrix
#define glPopMatrix cglab_web_glPopMatrix
#define glLoadMatrixf cglab_web_glLoadMatrixf
#define glLoadMatrixd cglab_web_glLoadMatrixd
#define glMultMatrixf cglab_web_glMultMatrixf
#define glMultMatrixd cglab_web_glMultMatrixd
#define glFrustum cglab_web_glFrustum
#define glOrtho cglab_web_glOrtho
#define glTranslatef cglab_web_glTranslatef
#define glTranslated cglab_web_glTranslated
#define glRotatef cglab_web_glRotatef
#define glRotated cglab_web_glRotated
#define glScalef cglab_web_glScalef
#define glScaled cglab_web_glScaled
#define glGetFloatv cglab_web_glGetFloatv
#define glGetDoublev cglab_web_glGetDoublev
#define glClipPlane cglab_web_glClipPlane
#define glLightfv cglab_web_glLightfv
#define glLightf cglab_web_glLightf
#define glLightModelfv cglab_web_glLightModelfv
#define glLightModeli cglab_web_glLightModeli
#define glMaterialfv cglab_web_glMaterialfv
#define glMaterialf cglab_web_glMaterialf
#define glColorMaterial cglab_web_glColorMaterial
#define glShadeModel cglab_web_glShadeModel
#define glTexEnvi cglab_web_glTexEnvi
#define glPointSize cglab_web_glPointSize
#define glLineWidth cglab_web_glLineWidth
#define glEnableClientState cglab_web_glEnableClientState
#define glDisableClientState cglab_web_glDisableClientState
#define glVertexPointer cglab_web_glVertexPointer
#define glNormalPointer cglab_web_glNormalPointer
#define glColorPointer cglab_web_glColorPointer
#define glTexCoordPointer cglab_web_glTexCoordPointer
#define glDrawArrays cglab_web_glDrawArrays
#define glDrawElements cglab_web_glDrawElements
#define glPushAttrib cglab_web_glPushAttrib
#define glPopAttrib cglab_web_glPopAttrib
#define glPushClientAttrib cglab_web_glPushClientAttrib
#define glPopClientAttrib cglab_web_glPopClientAttrib
#define glGenLists cglab_web_glGenLists
#define glNewList cglab_web_glNewList
#define glEndList cglab_web_glEndList
#define glCallList cglab_web_glCallList
#define glDeleteLists cglab_web_glDeleteLists
#define glWindowPos2i cglab_web_glWindowPos2i
#define glRasterPos2i cglab_web_glRasterPos2i
#define glPixelZoom cglab_web_glPixelZoom
#define glDrawPixels cglab_web_glDrawPixels
#define glReadPixels cglab_web_glReadPixels
#define glBindTexture cglab_web_glBindTexture
#define glTexImage2D cglab_web_glTexImage2D
#define glBindBuffer cglab_web_glBindBuffer
#define glBufferData cglab_web_glBufferData
#define glBufferSubData cglab_web_glBufferSubData
#define glDeleteBuffers cglab_web_glDeleteBuffers
#define glDepthRange cglab_web_glDepthRange
#define glPushDebugGroup cglab_web_glPushDebugGroup
#define glPopDebugGroup cglab_web_glPopDebugGroup
#define glBlendFunc cglab_web_glBlendFunc
#define glDepthFunc cglab_web_glDepthFunc
#define glDepthMask cglab_web_glDepthMask
#define glCullFace cglab_web_glCullFace
#define glFrontFace cglab_web_glFrontFace
#define glColorMask cglab_web_glColorMask
#define glPolygonOffset cglab_web_glPolygonOffset
#define glClear cglab_web_glClear
#define glClearColor cglab_web_glClearColor
#endif

#endif  // __EMSCRIPTEN__
