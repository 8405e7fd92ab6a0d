#pragma once
// The text strip of a video frame: a dark band along the bottom with one line of text in a
// built-in 5 x 7 pixel font (upper-case letters, digits and common punctuation), so that frames
// carry method, terrain, level, time and outcome without a font library.

#include <string_view>

#include "engine/render/image.h"

namespace unipoint {

// Darkens the bottom `band_px` rows and writes `text` into them at `scale` pixels per font pixel.
// Lower-case letters are drawn as upper-case; characters without a glyph as a blank.
void draw_text_strip(RgbImage* image, std::string_view text, int scale = 2, int band_px = 0);

// Writes `text` with its top-left corner at (x, y), clipped to the image.
void draw_text(RgbImage* image, int x, int y, std::string_view text, int scale,
               const std::uint8_t rgb[3]);

}  // namespace unipoint
