# render/: the OpenGL 3.3 renderer, the OSMesa context and the window (filled by the renderer issue).
