// libsoftgl.so is softgl_core linked whole-archive; this file is only the target source.
