// Part 3 entry points (raster position, pixel path, bitmaps, accumulation,
// selection/feedback, evaluators, buffer objects, occlusion queries),
// included by proc_table.cpp next to entry_points.inc.
#define SGL_P3_RASTER(s) \
  SGL_ENTRY(glRasterPos2##s) SGL_ENTRY(glRasterPos3##s) SGL_ENTRY(glRasterPos4##s) \
  SGL_ENTRY(glRasterPos2##s##v) SGL_ENTRY(glRasterPos3##s##v) SGL_ENTRY(glRasterPos4##s##v) \
  SGL_ENTRY(glWindowPos2##s) SGL_ENTRY(glWindowPos3##s) SGL_ENTRY(glWindowPos2##s##v) SGL_ENTRY(glWindowPos3##s##v) \
  SGL_ALIAS(glWindowPos2##s##ARB, glWindowPos2##s) SGL_ALIAS(glWindowPos3##s##ARB, glWindowPos3##s) \
  SGL_ALIAS(glWindowPos2##s##v##ARB, glWindowPos2##s##v) SGL_ALIAS(glWindowPos3##s##v##ARB, glWindowPos3##s##v)
SGL_P3_RASTER(s) SGL_P3_RASTER(i) SGL_P3_RASTER(f) SGL_P3_RASTER(d)
#undef SGL_P3_RASTER
SGL_ENTRY(glBitmap) SGL_ENTRY(glDrawPixels) SGL_ENTRY(glCopyPixels)
SGL_ENTRY(glPixelTransferf) SGL_ENTRY(glPixelTransferi) SGL_ENTRY(glPixelZoom)
SGL_ENTRY(glPixelMapfv) SGL_ENTRY(glPixelMapuiv) SGL_ENTRY(glPixelMapusv)
SGL_ENTRY(glGetPixelMapfv) SGL_ENTRY(glGetPixelMapuiv) SGL_ENTRY(glGetPixelMapusv)
SGL_ENTRY(glAccum)
SGL_ENTRY(glRenderMode) SGL_ENTRY(glSelectBuffer) SGL_ENTRY(glFeedbackBuffer) SGL_ENTRY(glPassThrough)
SGL_ENTRY(glInitNames) SGL_ENTRY(glPushName) SGL_ENTRY(glPopName) SGL_ENTRY(glLoadName)
SGL_ENTRY(glMap1f) SGL_ENTRY(glMap1d) SGL_ENTRY(glMap2f) SGL_ENTRY(glMap2d)
SGL_ENTRY(glGetMapfv) SGL_ENTRY(glGetMapdv) SGL_ENTRY(glGetMapiv)
SGL_ENTRY(glMapGrid1f) SGL_ENTRY(glMapGrid1d) SGL_ENTRY(glMapGrid2f) SGL_ENTRY(glMapGrid2d)
SGL_ENTRY(glEvalCoord1f) SGL_ENTRY(glEvalCoord1d) SGL_ENTRY(glEvalCoord1fv) SGL_ENTRY(glEvalCoord1dv)
SGL_ENTRY(glEvalCoord2f) SGL_ENTRY(glEvalCoord2d) SGL_ENTRY(glEvalCoord2fv) SGL_ENTRY(glEvalCoord2dv)
SGL_ENTRY(glEvalPoint1) SGL_ENTRY(glEvalPoint2) SGL_ENTRY(glEvalMesh1) SGL_ENTRY(glEvalMesh2)
SGL_ENTRY(glGenBuffers) SGL_ENTRY(glDeleteBuffers) SGL_ENTRY(glIsBuffer) SGL_ENTRY(glBindBuffer)
SGL_ENTRY(glBufferData) SGL_ENTRY(glBufferSubData) SGL_ENTRY(glGetBufferSubData)
SGL_ENTRY(glMapBuffer) SGL_ENTRY(glUnmapBuffer) SGL_ENTRY(glGetBufferParameteriv) SGL_ENTRY(glGetBufferPointerv)
SGL_ALIAS(glGenBuffersARB, glGenBuffers) SGL_ALIAS(glDeleteBuffersARB, glDeleteBuffers)
SGL_ALIAS(glIsBufferARB, glIsBuffer) SGL_ALIAS(glBindBufferARB, glBindBuffer)
SGL_ALIAS(glBufferDataARB, glBufferData) SGL_ALIAS(glBufferSubDataARB, glBufferSubData)
SGL_ALIAS(glGetBufferSubDataARB, glGetBufferSubData) SGL_ALIAS(glMapBufferARB, glMapBuffer)
SGL_ALIAS(glUnmapBufferARB, glUnmapBuffer) SGL_ALIAS(glGetBufferParameterivARB, glGetBufferParameteriv)
SGL_ALIAS(glGetBufferPointervARB, glGetBufferPointerv)
SGL_ENTRY(glGenQueries) SGL_ENTRY(glDeleteQueries) SGL_ENTRY(glIsQuery) SGL_ENTRY(glBeginQuery)
SGL_ENTRY(glEndQuery) SGL_ENTRY(glGetQueryiv) SGL_ENTRY(glGetQueryObjectiv) SGL_ENTRY(glGetQueryObjectuiv)
SGL_ALIAS(glGenQueriesARB, glGenQueries) SGL_ALIAS(glDeleteQueriesARB, glDeleteQueries)
SGL_ALIAS(glIsQueryARB, glIsQuery) SGL_ALIAS(glBeginQueryARB, glBeginQuery) SGL_ALIAS(glEndQueryARB, glEndQuery)
SGL_ALIAS(glGetQueryivARB, glGetQueryiv) SGL_ALIAS(glGetQueryObjectivARB, glGetQueryObjectiv)
SGL_ALIAS(glGetQueryObjectuivARB, glGetQueryObjectuiv)
SGL_ENTRY(glGenRenderbuffersEXT) SGL_ENTRY(glDeleteRenderbuffersEXT) SGL_ENTRY(glIsRenderbufferEXT)
SGL_ENTRY(glBindRenderbufferEXT) SGL_ENTRY(glRenderbufferStorageEXT) SGL_ENTRY(glGetRenderbufferParameterivEXT)
SGL_ENTRY(glGenFramebuffersEXT) SGL_ENTRY(glDeleteFramebuffersEXT) SGL_ENTRY(glIsFramebufferEXT)
SGL_ENTRY(glBindFramebufferEXT) SGL_ENTRY(glCheckFramebufferStatusEXT) SGL_ENTRY(glFramebufferTexture1DEXT)
SGL_ENTRY(glFramebufferTexture2DEXT) SGL_ENTRY(glFramebufferTexture3DEXT) SGL_ENTRY(glFramebufferRenderbufferEXT)
SGL_ENTRY(glGetFramebufferAttachmentParameterivEXT) SGL_ENTRY(glGenerateMipmapEXT)
