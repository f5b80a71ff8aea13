#pragma once
// The project's conventions, stated once.
//
// Units: SI throughout (m, s, kg, N, rad inside the code; degrees only at the user interface).
//
// Hull (body-fixed) frame: x forward (toward the bow), y to port, z up; right-handed.
// z = 0 is the baseline (keel line); KB, KG and KM are heights above it. Meshes in other
// axes or units are brought into this frame on import (ImportOptions).
//
// Earth frame: same axes when the ship is upright; the calm free surface is z = 0.
// Floating position (draft T at x_ref, heel phi, trim theta): a hull point p maps to
//   p_e = R_y(theta) R_x(phi) (p - c) + c - (0, 0, T),  c = (x_ref, 0, T),
// so the point on the centre plane at x_ref and height T stays on the surface.
// Positive heel phi is a right-handed rotation about +x: port side up, starboard down.
// Positive trim theta is a right-handed rotation about +y: bow down (trim by the head).
//
// Station planes are x_e = const. A station contour lives in (y, z) of that plane and is
// drawn as seen from ahead: +y (port) to the right, +z up. In the paper's notation
// (seed 000: O-chi-x-y) chi = our x, the paper's lateral x = our y, the paper's vertical y = our z.
