// The PNG writer of the run picture: libpng at zlib's fastest level with the Sub filter. cairo's
// own writer takes libpng's defaults (level 6, every filter tried per row), which cost a quarter
// of a whole run on a big map; the pixels are the same, the file somewhat larger.
#pragma once

#include <cairo.h>

#include <string>

namespace manobra::planning::picture {

/// Writes an ARGB32 image surface to `path` as 8-bit RGBA (unpremultiplied, as cairo's writer
/// does). An empty string on success, else what went wrong.
std::string write_png(cairo_surface_t* surface, const std::string& path);

}  // namespace manobra::planning::picture
