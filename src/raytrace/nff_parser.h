// Reader for Eric Haines' Neutral File Format (SPD-NFF.TXT of the SPD distribution), the format of
// the Standard Procedural Databases: v (from/at/up/angle/hither/resolution), b, l, f, c, s, p, pp.
#pragma once

#include <string>

#include "core/text_input.h"
#include "raytrace/scene.h"

namespace cglab::raytrace {

// NFF leaves light and ambient intensities open; like SPD-Readme.txt suggests, each light and the
// ambient get sqrt(#lights) / (2 · #lights) (times a light's own color where one is given).
// `f r g b Kd Ks Shine T ior` becomes ka = kd = Kd·rgb, ks = Ks (white highlight),
// reflect = Ks, transmit = T. The view maps to an equivalent frustum (near 1, square pixels, the
// angle spanning the centers of the outer pixel rows and columns).
Scene parse_nff(TextInput& input);
Scene read_nff_file(const std::string& path);
// NFF text already in memory (the SPD scene cache, checked before it is parsed), named `name` in
// messages, with the limits of read_nff_file.
Scene parse_nff_text(const std::string& name, std::string text);

}  // namespace cglab::raytrace
