# unipoint_render: off-screen rendering (OSMesa, loaded at run time) and video (libavcodec).
# Its own library so that nothing else links libav or needs GL headers.
unipoint_library(unipoint_render
  SOURCES camera.cc env_scene.cc gl_context.cc render_geometry.cc scene_renderer.cc
          text_overlay.cc video_writer.cc
  PUBLIC_DEPS unipoint_engine unipoint_robots unipoint_terrains Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::LIBAV ${CMAKE_DL_LIBS})
# GL and OSMesa headers only: the library itself is dlopen'ed (engine/render/gl_context.h)
target_include_directories(unipoint_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
