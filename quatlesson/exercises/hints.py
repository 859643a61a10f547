"""The hints of every exercise, two or three steps each, in the order ``hint(id)`` gives them.

A hint points the way and never gives the answer: a test reads every hint with its
exercise's own checker and fails if any of them would pass. The hints of exercises that
can be handed out graded (the problem set's) give the method only, no value of the answer:
they are shipped in graded hand-outs too. Each student of the problem set has their own
numbers (a variant), so its hints name no number of one variant: they hold for every one.
"""

from __future__ import annotations

HINTS: dict[str, tuple[str, ...]] = {
    # ----- 00 start here
    "dot-product": (
        "Multiply the matching parts of u and v: first with first, second with second, "
        "third with third.",
        "Then add those three products: a dot product is one number, not a vector.",
        "In code: np.dot(u, v), or sum(a * b for a, b in zip(u, v)).",
    ),
    "cross-product": (
        "The cross product of two 3D vectors is a vector perpendicular to both.",
        "Its x part is u_y v_z - u_z v_y; the y and z parts follow by turning the letters "
        "x -> y -> z -> x.",
        "In code: np.cross(u, v). The order matters: v × u is the opposite vector.",
    ),
    # ----- 01 complex numbers
    "rotate-2d": (
        "Write the point as a complex number: x + iy.",
        "A turn by θ counterclockwise is a multiplication by e^(iθ). What number is e^(iθ) "
        "for the angle printed (for a quarter turn it is i)?",
        'In code: cmath.exp(1j * math.radians(numbers["degrees"])) is that number; multiply '
        "the point by it.",
    ),
    "turn-by-45": (
        "Multiplying by e^(iθ) turns every point of the plane by θ.",
        "cmath and math take angles in radians: math.radians converts degrees.",
        "cmath.exp(1j * angle) gives e^(i·angle) as a Python complex number.",
    ),
    "undo-quarter-turn": (
        "Undoing a turn by θ is a turn by -θ, the other way round.",
        "Or: you want the number z with (the turn)·z = 1, that is z = 1 / (the turn).",
        "In Python, i is written 1j, and e^(iθ) is cmath.exp(1j * θ), θ in radians.",
    ),
    # ----- 02 the i, j, k rules
    "q1-plus-q2": (
        "Quaternions add part by part, like vectors: w with w, i with i, j with j, k with k.",
        "Write both as four numbers (w, x, y, z) and add the four pairs.",
        "Check each part yourself: a part that only one of them has stays in the sum (the "
        "lecture page's own sum drops one).",
    ),
    "ij-products": (
        "Hamilton's rules: i² = j² = k² = ijk = -1.",
        "Along the cycle i -> j -> k -> i, the product of two neighbours is the third one, "
        "with a plus sign; against the cycle, with a minus sign.",
        'In code, with `from quatlesson import i, j, k`: a dict {"ij": i * j, ...} '
        "with all six products.",
    ),
    "ijk-product": (
        "Multiply from the left: first the first two units, then that result times the third.",
        "Use the rule for two different units (ij = k, ji = -k, and round the cycle), then "
        "the rule for a unit times itself.",
    ),
    "inverse-q1": (
        "The inverse satisfies q q⁻¹ = 1; for a quaternion, q⁻¹ = q* / |q|².",
        "The conjugate q* flips the sign of the i, j and k parts; |q|² is the sum of the "
        "squares of the four parts.",
        "Divide each part of the conjugate by |q1|².",
    ),
    # ----- 03 rotating a point
    "other-quaternion": (
        "In p' = q p q*, q appears twice: what happens if both q's change sign?",
        "Change the sign of all four parts of q.",
    ),
    "axis-angle-quaternion": (
        "First make the axis a unit vector: divide it by its length.",
        "q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k): mind the half angle.",
        "math.cos and math.sin take radians: use math.radians(θ) / 2.",
    ),
    "rotate-point": (
        "Write the point as a pure quaternion, p = x i + y j + z k (Quaternion.from_point).",
        "Make q for the turn printed: Quaternion.from_axis_angle with degrees=True.",
        "Compute q p q* (q first, its conjugate last); the vector part of the result is the "
        "turned point.",
    ),
    "half-turn-x": (
        "q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k): use the half angle.",
        "For θ = 180°, θ/2 = 90°. What are cos 90° and sin 90°?",
        "The axis is a coordinate axis, so only its unit (i for x, j for y, k for z) is there "
        "beside the w part.",
    ),
    "rotate-diagonal": (
        "Make the diagonal axis a unit vector first: its length is √3.",
        "Build q from that axis and the angle (mind the half angle), then compute q p q* "
        "with p the point as a pure quaternion.",
        'Or in one line: Quaternion.from_axis_angle(axis, numbers["degrees"], '
        "degrees=True).rotate(point).",
    ),
    # ----- 04 composing rotations
    "compose": (
        "Write q1 and q2, the quaternions of the first turn and of the second (half angles).",
        "'First q1, then q2' is the single quaternion q2 q1: the one applied first stands "
        "on the right.",
        "Multiply them in that order.",
    ),
    "undo-composition": (
        "'First q1, then q2' is one quaternion, q = q2 q1.",
        "Undoing a rotation is its inverse; for a unit quaternion that is its conjugate.",
        "The conjugate of a product reverses the order: (q2 q1)* = q1* q2*.",
    ),
    "composed-axis-angle": (
        "Turning by q1 first, then by q2, is the single quaternion q2 q1 (the first one on "
        "the right).",
        "Read the rotation off q: θ = 2·atan2(|v|, w) and the axis is v / |v|.",
        "Or ask q itself: q.to_axis_angle(degrees=True).",
    ),
    "body-axes": (
        "After the yaw q1, the drone's own y axis no longer points along the world's y: "
        "it points along q1 y q1* (rotate (0, 1, 0) by q1).",
        "The pitch is a turn about that direction, done after q1, so it stands on the left: "
        "(the pitch about q1 y q1*) q1.",
        "That product simplifies to q1 and q2 in the order the turns are made: about the "
        "object's own axes, 'first q1, then q2' is q1 q2, not q2 q1.",
    ),
    # ----- 05 the sample question
    "sample-question": (
        "0.707 is √2/2 rounded, so |q| is not exactly 1: normalise q first.",
        "The angle is θ = 2·atan2(|v|, w), where v is the vector part of q.",
        "The axis is v / |v|. Give (axis, angle).",
    ),
    "read-identity": (
        "A real q has no vector part: v is the zero vector.",
        "θ = 2·atan2(|v|, w): what angle is that (for w < 0, read -q, the same rotation), and "
        "does the axis matter then?",
        "If any axis will do, give None as the axis.",
    ),
    "read-half-turn": (
        "Write q as w + xi + yj + zk: here w = 0.",
        "θ = 2·atan2(|v|, w); w = 0 means cos(θ/2) = 0.",
        "The axis is v / |v|.",
    ),
    "read-minus-q": (
        "-q is the same rotation as q: you may read it with every sign flipped.",
        "Normalise first (a printed 0.707 is rounded), then θ = 2·atan2(|v|, w) and "
        "axis = v / |v|.",
    ),
    "read-third-turn": (
        "Here |q| = 1 already, and the three parts of the vector part have one size.",
        "θ = 2·atan2(|v|, w), with |v| the length of the vector part.",
        "The axis is v / |v|: a unit vector along the diagonal.",
    ),
    "read-not-unit": (
        "|q| is not 1 here: normalise first (divide every part by |q|).",
        "Then θ = 2·atan2(|v|, w) and the axis is v / |v|.",
    ),
    # ----- 06 animating rotations, 07 the alternatives
    "alt-constant-speed": (
        "Slerp turns at constant speed: every frame turns by the same angle.",
        "Count the steps between the frames from t = 0 to t = 1.",
        "Divide the whole angle by the number of steps.",
    ),
    "alt-euler-to-quaternion": (
        "Intrinsic z-y'-x'' angles give the quaternion q_z(yaw) q_y(pitch) q_x(roll).",
        "A pitch of 0 gives q_y = 1: only the yaw about z and the roll about x are left.",
        "Build both with Quaternion.from_axis_angle and multiply them in that order.",
    ),
    "alt-repair-quaternion": (
        "A rotation quaternion must have norm 1: compute |q| from its four parts.",
        "Divide every part by |q| (q.normalized() does it).",
    ),
    "anim-sphere-point": (
        "Write q as w + xi + yj + zk: cos 60° = 0.5 and sin 60° ≈ 0.866.",
        "The projection keeps the direction of the vector part (x, y, z) and divides it by 1 + w.",
        "Here the vector part is along z, so the point is on the z axis.",
    ),
    "anim-nlerp-angle": (
        "nlerp mixes the two 4-vectors: m = (1 − t) q0 + t q1, then divides by |m|.",
        "With q0 = (1, 0, 0, 0) and q1 = (0.5, 0, 0, 0.866), m = (0.875, 0, 0, 0.2165).",
        "The angle turned is 2·atan2(|v|, w) of m; dividing by |m| does not change it.",
    ),
    "alt-ring-axes": (
        "The outer ring turns about z; the inner ring about the object's x axis.",
        "With yaw 0 and roll 0, the inner ring's axis is x turned by the pitch about y.",
        "Measure the angle between that axis and z (as lines).",
    ),
    # ----- 08 quaternions in practice
    "practice-to-xyzw": (
        "Read q's four parts first: w is the number without i, j or k.",
        "scipy and ROS store the scalar LAST: first the i, j and k parts, then w.",
        "In code: q.to_xyzw().",
    ),
    "practice-from-scipy": (
        "as_quat() gives [x, y, z, w]: which of its numbers is the scalar?",
        "Move the last number to the front; the other three keep their order.",
        "In code: Quaternion.from_xyzw(...) with the printed numbers.",
    ),
    "practice-antiparallel": (
        "u × v = 0 here, so the usual axis u × v does not exist.",
        "Any axis perpendicular to u, with a half turn (180°), takes u to -u.",
        "A half turn about a unit axis a is cos 90° + sin 90° a: just a as a pure quaternion.",
    ),
    "practice-body-rate": (
        "ω is constant, so the body turns by |ω| t radians about ω's direction.",
        "The turn is Δ = exp(½ ω t) = cos(|ω| t / 2) + sin(|ω| t / 2)(ω / |ω|).",
        "ω is in the body's own axes: q̇ = ½ q ω, so Δ goes on the right of q0.",
    ),
    "practice-log": (
        "Write q as cos(θ/2) + sin(θ/2) a: what are θ/2 and a here?",
        "For a unit q, log q is the pure quaternion (θ/2) a, the angle in radians.",
        "In code: log from quatlesson.practice.",
    ),
    "practice-vertex-cost": (
        "Converting q to its 3×3 matrix is done once, whatever the number of vertices.",
        "A 3×3 matrix times one point takes 3 rows × 3 multiplications.",
    ),
    # ----- 09 the problem set
    "ps-complex-2d": (
        "Write the point as a complex number x + yj.",
        "Multiply by e^(iθ), with θ in radians (math.radians converts degrees).",
        "The new point is the real and imaginary parts of the product.",
    ),
    "ps-inverse": (
        "q⁻¹ = q* / |q|²: the conjugate, divided by the squared norm.",
        "q* flips the sign of the i, j and k parts; |q|² is the sum of the four squares.",
        "Check your answer: q times it must give 1.",
    ),
    "ps-vector-to-vector": (
        "The smallest rotation turns about an axis perpendicular to both directions: u × v.",
        "Its angle is the angle between u and v: cos θ = u·v / (|u| |v|).",
        "Build q from that axis and that angle (Quaternion.from_axis_angle normalises the "
        "axis for you).",
    ),
    "ps-composition-order": (
        "First q1 about the first axis, then q2 about the second: one quaternion, q2 q1 "
        "(the first on the right).",
        "Turn the point with it: q p q*, or q.rotate(point).",
        "Check by hand: turn the point one step at a time and compare.",
    ),
    "ps-sequence-of-turns": (
        "About fixed axes, each new turn multiplies on the left.",
        "So three turns, first q1, then q2, then q3, make q3 q2 q1.",
    ),
    "ps-read-rotation": (
        "Its w is negative: you may read -q instead, which is the same rotation.",
        "θ = 2·atan2(|v|, w), with |v| the length of the vector part.",
        "The axis is v / |v|. Give (axis, angle in degrees).",
    ),
    "ps-undo-rotation": (
        "The point was turned by q: now = q before q*.",
        "Undo it with the inverse rotation, q* now q.",
        "q is a unit quaternion, so its inverse is its conjugate: q.conjugate().rotate(...).",
    ),
    "ps-slerp-halfway": (
        "Normalise both quaternions first: their parts are printed rounded.",
        "Shortest path: when q0·q1 < 0, use -q1 instead (the same orientation).",
        "Halfway along the arc is slerp(q0, q1, 0.5).",
    ),
    "ps-gimbal-lock": (
        "At pitch = ±90°, yaw and roll turn about the same line: only a combination of "
        "the two matters.",
        "Try it: compare from_euler for the given angles with from_euler for yaw = 0 and "
        "a few rolls (up to the sign of the quaternion).",
        "Mind the sign: try a positive and a negative roll, and keep the one whose "
        "quaternion matches.",
    ),
    "ps-small-step": (
        "Doing s n times (n, the number of steps) is s to the power n, which must be q.",
        "So s = q ** (1 / n); or build s from the same axis and an n-th of the angle.",
    ),
    "ps-slerp-closed-form": (
        "cos Ω = q0 · q1, the dot product of the two 4-vectors: with q0 = 1, that is q1's w.",
        "The weights are sin((1 − t)Ω)/sin Ω for q0 and sin(tΩ)/sin Ω for q1, at the t given.",
        "Check: the result has norm 1 and lies between q0 and q1 (positive dot products "
        "with both).",
    ),
    "ps-sphere-opposite": (
        "Recover q from p: w = (1 − |p|²)/(1 + |p|²) and (x, y, z) = 2p/(1 + |p|²).",
        "Negate all four parts, then project again: (x, y, z)/(1 + w).",
    ),
    "ps-keyframe-sign": (
        "q and −q are the same orientation; an animation needs neighbours with a dot ≥ 0.",
        "Compare k2 with the key just before it, k1, not with the first key.",
        "If k1 · k2 < 0, use −k2 (normalise first: the parts are printed rounded).",
    ),
    "ps-gimbal-axes-angle": (
        "The outer (yaw) ring's axis is z; the inner (roll) ring's axis is the object's x.",
        "Yaw turns about z and roll about the roll axis itself: neither changes the angle.",
        "So only the pitch counts: turn x by the pitch alone and measure its angle with z "
        "(as lines).",
    ),
}
