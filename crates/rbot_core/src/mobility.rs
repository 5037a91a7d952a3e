//! The mobility of a mechanism by the Grübler–Kutzbach criterion (chapter 2 of the notes,
//! equations (2.4.4)–(2.4.6)).
//!
//! A mechanism is a set of `N` rigid bodies (body `0` is the ground, counted in `N`) joined by `J`
//! joints; joint `i` is a lower pair that leaves `fᵢ` relative freedoms between the two bodies it
//! connects. In a motion space of dimension `d` (`d = 6` in general space, `d = 3` for planar and
//! spherical mechanisms) every moving body has `d` freedoms and every joint removes `d − fᵢ` of
//! them, so the mobility is
//!
//! ```text
//! M = d(N − 1) − Σ (d − fᵢ) = d(N − 1 − J) + Σ fᵢ
//! ```
//!
//! For a connected body–joint graph the number of independent loops is its cyclomatic number
//! `c = J − N + 1`, and the same count reads `M = Σ fᵢ − d·c` (one closure equation of `d`
//! components per loop). [`analyze`] computes both forms from the graph and checks that it is
//! connected; [`MobilityReport`] carries every number used so that a user interface can fill the
//! formula in.
//!
//! The criterion only counts: it assumes every constraint is independent and every freedom moves
//! something that matters. Two kinds of exception are therefore data on the [`Mechanism`]:
//! - **idle freedoms** ([`Mechanism::idle`]): freedoms that move nothing of interest, such as the
//!   spin of a rod with a spherical joint at each end about the line through their centres;
//! - **redundant constraints** ([`Mechanism::redundant`]): closure equations that special geometry
//!   satisfies automatically (parallel or intersecting axes, Bennett's proportions), so the
//!   criterion undercounts; a planar mechanism counted with `d = 6` is the classic case.
//!
//! The effective mobility reported is `M − idle + redundant`. Neither number can be derived from
//! the graph alone; presets declare them with their reasons, and [`analyze`] adds automatic
//! warnings where it can see a likely case (e.g. a loop of revolute and prismatic joints counted in
//! space).
//!
//! Presets: [`four_bar`], [`slider_crank`], [`rssr`], [`scara`], [`stewart_gough`], [`delta`],
//! [`homework1_rprp`] and [`bennett`]; seeded exercises: [`random_mechanism`].

use std::fmt;
use std::str::FromStr;

/// The most bodies (ground included) [`analyze`] accepts.
pub const MAX_BODIES: usize = 64;
/// The most joints [`analyze`] accepts.
pub const MAX_JOINTS: usize = 128;

/// A lower kinematic pair (plus the universal joint, which is two revolutes with intersecting axes
/// and is counted like a two-freedom pair), with the number of relative freedoms `f` it allows.
///
/// | letter | pair | f |
/// |---|---|---|
/// | R | revolute (turning) | 1 |
/// | P | prismatic | 1 |
/// | H | helical (screw) | 1 |
/// | C | cylindrical | 2 |
/// | U | universal (Hooke) | 2 |
/// | S | spherical | 3 |
/// | E | planar pair | 3 |
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum JointKind {
    /// Revolute (turning) pair: rotation about one axis, `f = 1`.
    R,
    /// Prismatic pair: sliding along one direction, `f = 1`.
    P,
    /// Helical (screw) pair: rotation coupled to sliding by the pitch, `f = 1`.
    H,
    /// Cylindrical pair: rotation about and sliding along one axis, `f = 2`.
    C,
    /// Universal (Hooke) joint: rotations about two intersecting perpendicular axes, `f = 2`.
    U,
    /// Spherical pair (ball and socket): any rotation about a point, `f = 3`.
    S,
    /// Planar pair: two translations in a plane and the rotation about its normal, `f = 3`.
    E,
}

impl JointKind {
    /// Every kind, by increasing freedoms (the order of [`MobilityReport::kind_counts`]).
    pub const ALL: [Self; 7] = [
        Self::R,
        Self::P,
        Self::H,
        Self::C,
        Self::U,
        Self::S,
        Self::E,
    ];

    /// The relative freedoms `f` of the pair: 1 for R, P, H; 2 for C, U; 3 for S, E.
    ///
    /// ```
    /// use rbot_core::mobility::JointKind;
    /// assert_eq!(JointKind::S.freedoms(), 3);
    /// ```
    pub fn freedoms(self) -> u32 {
        match self {
            Self::R | Self::P | Self::H => 1,
            Self::C | Self::U => 2,
            Self::S | Self::E => 3,
        }
    }

    /// The constraints `u = d − f` the pair imposes in a space of dimension `d` (`0` if `f ≥ d`).
    pub fn constraints(self, space: MotionSpace) -> u32 {
        space.dimension().saturating_sub(self.freedoms())
    }

    /// The one-letter symbol: `'R'`, `'P'`, `'H'`, `'C'`, `'U'`, `'S'` or `'E'`.
    pub fn letter(self) -> char {
        match self {
            Self::R => 'R',
            Self::P => 'P',
            Self::H => 'H',
            Self::C => 'C',
            Self::U => 'U',
            Self::S => 'S',
            Self::E => 'E',
        }
    }

    /// The name of the pair: "revolute", "prismatic", …
    pub fn name(self) -> &'static str {
        match self {
            Self::R => "revolute",
            Self::P => "prismatic",
            Self::H => "helical",
            Self::C => "cylindrical",
            Self::U => "universal",
            Self::S => "spherical",
            Self::E => "planar pair",
        }
    }

    /// One line saying what relative motion the pair allows.
    pub fn description(self) -> &'static str {
        match self {
            Self::R => "turns about one fixed axis (a hinge)",
            Self::P => "slides along one fixed direction",
            Self::H => "a screw: turning about the axis forces sliding along it by the pitch",
            Self::C => "turns about and slides along one axis, independently",
            Self::U => "two hinges with crossing perpendicular axes (a Hooke joint)",
            Self::S => "a ball in a socket: any rotation about its centre",
            Self::E => "one face sliding on another: two translations and a turn about the normal",
        }
    }

    /// The kind with this letter (either case), if any.
    ///
    /// ```
    /// use rbot_core::mobility::JointKind;
    /// assert_eq!(JointKind::from_letter('u'), Some(JointKind::U));
    /// assert_eq!(JointKind::from_letter('X'), None);
    /// ```
    pub fn from_letter(letter: char) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.letter() == letter.to_ascii_uppercase())
    }

    /// `true` if the pair has a planar version (R with its axis normal to the plane, P along it).
    pub fn is_planar_pair(self) -> bool {
        matches!(self, Self::R | Self::P)
    }

    /// The position of the kind in [`JointKind::ALL`].
    pub fn index(self) -> usize {
        match self {
            Self::R => 0,
            Self::P => 1,
            Self::H => 2,
            Self::C => 3,
            Self::U => 4,
            Self::S => 5,
            Self::E => 6,
        }
    }
}

impl fmt::Display for JointKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.letter())
    }
}

/// The text is not one of the letters R, P, H, C, U, S, E.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0:?} is not a joint letter (R, P, H, C, U, S or E)")]
pub struct UnknownJointLetter(pub String);

impl FromStr for JointKind {
    type Err = UnknownJointLetter;

    /// Reads one letter (either case, surrounding spaces ignored).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        let mut chars = t.chars();
        match (chars.next(), chars.next()) {
            (Some(c), None) => Self::from_letter(c),
            _ => None,
        }
        .ok_or_else(|| UnknownJointLetter(t.chars().take(20).collect()))
    }
}

/// The space the bodies move in, which fixes the freedoms `d` of a free body in the criterion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MotionSpace {
    /// General spatial motion: `d = 6` (three rotations, three translations), equation (2.4.4).
    Spatial,
    /// Planar motion, every body moving parallel to one plane: `d = 3`, equation (2.4.6).
    Planar,
    /// Spherical motion, every body turning about one common point: `d = 3`, equation (2.4.6).
    Spherical,
}

impl MotionSpace {
    /// Every motion space.
    pub const ALL: [Self; 3] = [Self::Planar, Self::Spherical, Self::Spatial];

    /// The freedoms of a free body: `d = 6` in space, `d = 3` in the plane or on the sphere.
    pub fn dimension(self) -> u32 {
        match self {
            Self::Spatial => 6,
            Self::Planar | Self::Spherical => 3,
        }
    }

    /// "spatial", "planar" or "spherical".
    pub fn name(self) -> &'static str {
        match self {
            Self::Spatial => "spatial",
            Self::Planar => "planar",
            Self::Spherical => "spherical",
        }
    }

    /// The space with this [`MotionSpace::name`], if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name.trim())
    }
}

/// One joint: a pair of some kind between two bodies (body indices, `0` = ground).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Joint {
    /// The pair.
    pub kind: JointKind,
    /// One body it connects.
    pub a: usize,
    /// The other body it connects.
    pub b: usize,
}

impl Joint {
    /// A `kind` joint between bodies `a` and `b`.
    pub fn new(kind: JointKind, a: usize, b: usize) -> Self {
        Self { kind, a, b }
    }
}

/// A declared exception to the plain count: how many freedoms (or constraints) and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Exception {
    /// How many idle freedoms, or redundant constraints.
    pub count: u32,
    /// Why, in one sentence.
    pub reason: String,
}

impl Exception {
    /// `count` freedoms or constraints for `reason`.
    pub fn new(count: u32, reason: impl Into<String>) -> Self {
        Self {
            count,
            reason: reason.into(),
        }
    }
}

/// A mechanism: `N` bodies (body `0` is the ground), joints between them, the motion space, and the
/// exceptions its author knows about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mechanism {
    /// A name to show.
    pub name: String,
    /// Where the bodies move: fixes `d`.
    pub space: MotionSpace,
    /// `N`, the number of bodies including the ground (body `0`).
    pub bodies: usize,
    /// The joints, `J` of them.
    pub joints: Vec<Joint>,
    /// Declared idle freedoms: counted by the criterion but moving nothing of interest; the
    /// effective mobility subtracts them.
    pub idle: Vec<Exception>,
    /// Declared redundant constraints: closure equations the geometry satisfies automatically, so
    /// the criterion undercounts; the effective mobility adds them back.
    pub redundant: Vec<Exception>,
    /// Caveats about the model (what was idealised and why the count is what it is).
    pub notes: Vec<String>,
}

impl Mechanism {
    /// A mechanism without exceptions or notes.
    pub fn new(
        name: impl Into<String>,
        space: MotionSpace,
        bodies: usize,
        joints: Vec<Joint>,
    ) -> Self {
        Self {
            name: name.into(),
            space,
            bodies,
            joints,
            idle: Vec::new(),
            redundant: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// Parses joints written `R0-1 S1-2 …` (a kind letter, then the two body indices separated by
    /// `-`; entries separated by spaces or commas) into a mechanism without exceptions.
    ///
    /// ```
    /// use rbot_core::mobility::{Mechanism, MotionSpace};
    /// let m = Mechanism::from_joint_list("four-bar", MotionSpace::Planar, 4, "R0-1 R1-2 R2-3 R3-0").unwrap();
    /// assert_eq!(m.joints.len(), 4);
    /// ```
    ///
    /// # Errors
    /// The first entry that is not `<letter><body>-<body>`, naming it and its position (1-based).
    /// The bodies are not checked here; [`analyze`] does that.
    pub fn from_joint_list(
        name: impl Into<String>,
        space: MotionSpace,
        bodies: usize,
        list: &str,
    ) -> Result<Self, String> {
        let mut joints = Vec::new();
        for (i, entry) in list
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|e| !e.is_empty())
            .enumerate()
        {
            if i >= MAX_JOINTS {
                return Err(format!("more than {MAX_JOINTS} joints"));
            }
            joints.push(parse_joint(entry).map_err(|e| format!("joint {}: {e}", i + 1))?);
        }
        Ok(Self::new(name, space, bodies, joints))
    }

    /// The joints in the form [`Mechanism::from_joint_list`] reads, separated by `sep`: `R0-1,R1-2`.
    pub fn joint_list(&self, sep: &str) -> String {
        self.joints
            .iter()
            .map(|j| format!("{}{}-{}", j.kind.letter(), j.a, j.b))
            .collect::<Vec<_>>()
            .join(sep)
    }

    /// Total declared idle freedoms (saturating).
    pub fn idle_total(&self) -> u32 {
        self.idle.iter().fold(0, |s, e| s.saturating_add(e.count))
    }

    /// Total declared redundant constraints (saturating).
    pub fn redundant_total(&self) -> u32 {
        self.redundant
            .iter()
            .fold(0, |s, e| s.saturating_add(e.count))
    }

    /// The Grübler–Kutzbach analysis of this mechanism; see [`analyze`].
    ///
    /// # Errors
    /// As [`analyze`].
    pub fn analyze(&self) -> Result<MobilityReport, MobilityError> {
        analyze(self)
    }
}

/// Reads one `<letter><body>-<body>` entry such as `S12-3`.
///
/// # Errors
/// What is wrong with the entry.
pub fn parse_joint(entry: &str) -> Result<Joint, String> {
    let entry = entry.trim();
    let shown: String = entry.chars().take(20).collect();
    let mut chars = entry.chars();
    let Some(letter) = chars.next() else {
        return Err("an empty entry".to_owned());
    };
    let kind = JointKind::from_letter(letter).ok_or_else(|| {
        format!("{shown:?} does not start with a joint letter (R, P, H, C, U, S or E)")
    })?;
    let rest = chars.as_str();
    let bad = || format!("{shown:?} is not written <letter><body>-<body>, e.g. R0-1");
    let (a, b) = rest.split_once('-').ok_or_else(bad)?;
    let body = |t: &str| {
        if t.is_empty() || t.len() > 4 || !t.bytes().all(|c| c.is_ascii_digit()) {
            None
        } else {
            t.parse::<usize>().ok()
        }
    };
    match (body(a), body(b)) {
        (Some(a), Some(b)) => Ok(Joint::new(kind, a, b)),
        _ => Err(bad()),
    }
}

/// Why a mechanism cannot be analysed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum MobilityError {
    /// `N = 0`: there must at least be the ground.
    #[error("a mechanism needs at least one body, the ground (body 0)")]
    NoBodies,
    /// More than [`MAX_BODIES`] bodies.
    #[error("{bodies} bodies is too many: at most {MAX_BODIES} (ground included)")]
    TooManyBodies {
        /// The number given.
        bodies: usize,
    },
    /// More than [`MAX_JOINTS`] joints.
    #[error("{joints} joints is too many: at most {MAX_JOINTS}")]
    TooManyJoints {
        /// The number given.
        joints: usize,
    },
    /// A joint names a body that does not exist.
    #[error(
        "joint {} connects body {body}, but the bodies are numbered 0 to {}",
        joint + 1,
        bodies.saturating_sub(1)
    )]
    BodyOutOfRange {
        /// The joint (0-based index; shown 1-based).
        joint: usize,
        /// The body it names.
        body: usize,
        /// `N`.
        bodies: usize,
    },
    /// A joint connects a body to itself.
    #[error("joint {} connects body {body} to itself; a joint needs two different bodies", joint + 1)]
    SelfJoint {
        /// The joint (0-based index; shown 1-based).
        joint: usize,
        /// The body.
        body: usize,
    },
    /// Some bodies have no chain of joints to the ground.
    #[error(
        "{} not connected to the ground (body 0) by any chain of joints",
        body_list(bodies)
    )]
    Disconnected {
        /// The bodies not connected to the ground, in order.
        bodies: Vec<usize>,
    },
    /// More idle freedoms declared than the joints have.
    #[error("{idle} idle freedoms are declared, but the joints only have Σf = {sum} freedoms")]
    TooManyIdle {
        /// Declared idle freedoms.
        idle: u32,
        /// `Σ fᵢ`.
        sum: u32,
    },
    /// More redundant constraints declared than the loops impose.
    #[error(
        "{redundant} redundant constraints are declared, but the loops only impose d·c = {max} closure equations"
    )]
    TooManyRedundant {
        /// Declared redundant constraints.
        redundant: u32,
        /// `d·c`.
        max: u32,
    },
}

fn body_list(bodies: &[usize]) -> String {
    let shown: Vec<String> = bodies.iter().take(8).map(ToString::to_string).collect();
    let more = if bodies.len() > 8 { ", …" } else { "" };
    match bodies {
        [b] => format!("body {b} is"),
        _ => format!("bodies {}{more} are", shown.join(", ")),
    }
}

/// Everything the criterion used and gave, so a user interface can fill the formula in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MobilityReport {
    /// The motion space.
    pub space: MotionSpace,
    /// `d`: 6 (spatial) or 3 (planar, spherical).
    pub d: u32,
    /// `N`, bodies including the ground.
    pub bodies: usize,
    /// `J`, joints.
    pub joints: usize,
    /// `fᵢ` of each joint, in order.
    pub freedoms: Vec<u32>,
    /// How many joints of each kind, in the order of [`JointKind::ALL`].
    pub kind_counts: [usize; 7],
    /// `Σ fᵢ`.
    pub sum_freedoms: u32,
    /// `c = J − N + 1`, the independent loops of the (connected) graph.
    pub loops: usize,
    /// `M = d(N − 1 − J) + Σ fᵢ`, the general form (2.4.4) / (2.4.6).
    pub mobility: i64,
    /// `M = Σ fᵢ − d·c`, the loop form (2.4.5); always equal to [`MobilityReport::mobility`].
    pub mobility_loop_form: i64,
    /// Declared idle freedoms (total).
    pub idle: u32,
    /// Declared redundant constraints (total).
    pub redundant: u32,
    /// `M − idle + redundant`.
    pub effective: i64,
    /// Warnings found from the graph itself (pairs that do not fit the motion space, a loop of
    /// revolutes and prismatics counted in space, a non-positive result).
    pub warnings: Vec<String>,
}

/// The general form `M = d(N − 1 − J) + Σ fᵢ` of the Grübler–Kutzbach criterion, equation (2.4.4)
/// with `d = 6` and (2.4.6) with `d = 3`.
///
/// ```
/// // A planar four-bar: d = 3, N = 4, J = 4, Σf = 4.
/// assert_eq!(rbot_core::mobility::grubler(3, 4, 4, 4), 1);
/// ```
pub fn grubler(d: u32, bodies: usize, joints: usize, sum_freedoms: u32) -> i64 {
    let n = i64::try_from(bodies).unwrap_or(i64::MAX / 16);
    let j = i64::try_from(joints).unwrap_or(i64::MAX / 16);
    i64::from(d)
        .saturating_mul(n.saturating_sub(1).saturating_sub(j))
        .saturating_add(i64::from(sum_freedoms))
}

/// The loop form `M = Σ fᵢ − d·c` of the criterion, equation (2.4.5), with `c` independent loops.
///
/// ```
/// // The four-bar has one loop: 4 − 3·1 = 1.
/// assert_eq!(rbot_core::mobility::grubler_loops(3, 4, 1), 1);
/// ```
pub fn grubler_loops(d: u32, sum_freedoms: u32, loops: usize) -> i64 {
    let c = i64::try_from(loops).unwrap_or(i64::MAX / 16);
    i64::from(sum_freedoms).saturating_sub(i64::from(d).saturating_mul(c))
}

/// Analyses `mechanism` with the Grübler–Kutzbach criterion: checks the body–joint graph (every
/// joint between two different existing bodies, every body connected to the ground, at most
/// [`MAX_BODIES`] bodies and [`MAX_JOINTS`] joints, the declared exceptions within bounds), then
/// computes
///
/// - `M = d(N − 1 − J) + Σ fᵢ` (general form, (2.4.4) with `d = 6`, (2.4.6) with `d = 3`),
/// - `c = J − N + 1` (independent loops of the connected graph),
/// - `M = Σ fᵢ − d·c` (loop form, (2.4.5); equal to the general form),
/// - `M_eff = M − idle + redundant` (with the declared exceptions),
///
/// and lists warnings it can see from the graph.
///
/// ```
/// use rbot_core::mobility::{analyze, rssr};
/// let r = analyze(&rssr()).unwrap();
/// // Spatial: M = 6(4 − 1 − 4) + (1 + 3 + 3 + 1) = 2, one loop, and the coupler's spin is idle.
/// assert_eq!((r.d, r.bodies, r.joints, r.sum_freedoms), (6, 4, 4, 8));
/// assert_eq!((r.mobility, r.mobility_loop_form, r.loops), (2, 2, 1));
/// assert_eq!((r.idle, r.effective), (1, 1));
/// ```
///
/// # Errors
/// A [`MobilityError`] naming the problem: no body, too many bodies or joints, a joint naming a
/// missing body or joining a body to itself, bodies not connected to the ground, more idle
/// freedoms than `Σ fᵢ`, or more redundant constraints than `d·c`.
pub fn analyze(mechanism: &Mechanism) -> Result<MobilityReport, MobilityError> {
    let n = mechanism.bodies;
    if n == 0 {
        return Err(MobilityError::NoBodies);
    }
    if n > MAX_BODIES {
        return Err(MobilityError::TooManyBodies { bodies: n });
    }
    let joints = &mechanism.joints;
    if joints.len() > MAX_JOINTS {
        return Err(MobilityError::TooManyJoints {
            joints: joints.len(),
        });
    }
    for (i, jt) in joints.iter().enumerate() {
        for body in [jt.a, jt.b] {
            if body >= n {
                return Err(MobilityError::BodyOutOfRange {
                    joint: i,
                    body,
                    bodies: n,
                });
            }
        }
        if jt.a == jt.b {
            return Err(MobilityError::SelfJoint {
                joint: i,
                body: jt.a,
            });
        }
    }
    let unreached = unreached_bodies(n, joints);
    if !unreached.is_empty() {
        return Err(MobilityError::Disconnected { bodies: unreached });
    }

    let space = mechanism.space;
    let d = space.dimension();
    let freedoms: Vec<u32> = joints.iter().map(|j| j.kind.freedoms()).collect();
    // At most 128 joints of at most 3 freedoms each.
    let sum_freedoms: u32 = freedoms.iter().sum();
    let mut kind_counts = [0; 7];
    for j in joints {
        kind_counts[j.kind.index()] += 1;
    }
    // Connected, so J ≥ N − 1.
    let loops = joints.len() + 1 - n;
    let mobility = grubler(d, n, joints.len(), sum_freedoms);
    let mobility_loop_form = grubler_loops(d, sum_freedoms, loops);

    let idle = mechanism.idle_total();
    if idle > sum_freedoms {
        return Err(MobilityError::TooManyIdle {
            idle,
            sum: sum_freedoms,
        });
    }
    let max_redundant = u32::try_from(loops).unwrap_or(u32::MAX).saturating_mul(d);
    let redundant = mechanism.redundant_total();
    if redundant > max_redundant {
        return Err(MobilityError::TooManyRedundant {
            redundant,
            max: max_redundant,
        });
    }
    let effective = mobility - i64::from(idle) + i64::from(redundant);

    let mut report = MobilityReport {
        space,
        d,
        bodies: n,
        joints: joints.len(),
        freedoms,
        kind_counts,
        sum_freedoms,
        loops,
        mobility,
        mobility_loop_form,
        idle,
        redundant,
        effective,
        warnings: Vec::new(),
    };
    report.warnings = warnings(mechanism, &report);
    Ok(report)
}

/// The bodies with no chain of joints to body 0, in order (`bodies ≥ 1`, joints in range).
fn unreached_bodies(bodies: usize, joints: &[Joint]) -> Vec<usize> {
    let mut reached = vec![false; bodies];
    reached[0] = true;
    // Relax until nothing changes: at most N passes over ≤ 128 joints.
    loop {
        let mut changed = false;
        for j in joints {
            if reached[j.a] != reached[j.b] {
                reached[j.a] = true;
                reached[j.b] = true;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    (0..bodies).filter(|&b| !reached[b]).collect()
}

fn warnings(m: &Mechanism, r: &MobilityReport) -> Vec<String> {
    let mut out = Vec::new();
    let list = |pred: &dyn Fn(JointKind) -> bool| -> Vec<String> {
        m.joints
            .iter()
            .enumerate()
            .filter(|(_, j)| pred(j.kind))
            .map(|(i, j)| format!("j{} ({})", i + 1, j.kind.letter()))
            .collect()
    };
    match m.space {
        MotionSpace::Planar => {
            let odd = list(&|k| !k.is_planar_pair());
            if !odd.is_empty() {
                out.push(format!(
                    "{} {} no planar form: a planar mechanism is built from R pairs (axes normal to \
                     the plane) and P pairs (sliding in it); the count uses f as given.",
                    odd.join(", "),
                    if odd.len() == 1 { "has" } else { "have" }
                ));
            }
        }
        MotionSpace::Spherical => {
            let odd = list(&|k| k != JointKind::R);
            if !odd.is_empty() {
                out.push(format!(
                    "{}: a spherical mechanism is built from R pairs whose axes all pass through \
                     one point; the count uses f as given.",
                    odd.join(", ")
                ));
            }
        }
        MotionSpace::Spatial => {
            if r.loops > 0 && m.joints.iter().all(|j| j.kind.is_planar_pair()) {
                out.push(format!(
                    "Every joint is R or P: if all R axes are parallel and all P axes normal to \
                     them, this is a planar mechanism, and with d = 6 the count undercounts by \
                     3 per loop (3c = {}): analyse it as planar.",
                    3 * r.loops
                ));
            }
        }
    }
    if r.effective == 0 {
        out.push(
            "The count gives 0: a structure that cannot move, unless special geometry makes some \
             constraints redundant."
                .to_owned(),
        );
    } else if r.effective < 0 {
        out.push(format!(
            "The count is negative: an over-constrained structure with {} more constraints than \
             needed to be rigid, unless special geometry makes some of them redundant.",
            -r.effective
        ));
    }
    out
}

// ---- Presets ------------------------------------------------------------------------------------

fn joints(list: &[(JointKind, usize, usize)]) -> Vec<Joint> {
    list.iter().map(|&(k, a, b)| Joint::new(k, a, b)).collect()
}

/// The planar four-bar linkage: ground 0, crank 1, coupler 2, rocker 3, four revolutes
/// `R0-1 R1-2 R2-3 R3-0`.
///
/// `N = 4`, `J = 4`, `Σf = 4`, `c = 1`; planar (`d = 3`): `M = 3(4 − 1 − 4) + 4 = 1`.
/// Counted in space it would give `6(−1) + 4 = −2`: the parallel axes make 3 of the 6 closure
/// equations automatic.
pub fn four_bar() -> Mechanism {
    use JointKind::R;
    let mut m = Mechanism::new(
        "Four-bar linkage",
        MotionSpace::Planar,
        4,
        joints(&[(R, 0, 1), (R, 1, 2), (R, 2, 3), (R, 3, 0)]),
    );
    m.notes.push(
        "All four hinge axes are parallel, so the links move in parallel planes and d = 3 applies."
            .to_owned(),
    );
    m
}

/// The planar slider-crank: ground 0, crank 1, connecting rod 2, slider 3;
/// `R0-1 R1-2 R2-3 P3-0`.
///
/// `N = 4`, `J = 4`, `Σf = 4`, `c = 1`; planar: `M = 3(4 − 1 − 4) + 4 = 1`.
pub fn slider_crank() -> Mechanism {
    use JointKind::{P, R};
    let mut m = Mechanism::new(
        "Slider-crank",
        MotionSpace::Planar,
        4,
        joints(&[(R, 0, 1), (R, 1, 2), (R, 2, 3), (P, 3, 0)]),
    );
    m.notes.push(
        "The slider's guide lies in the plane of motion and the hinge axes are normal to it."
            .to_owned(),
    );
    m
}

/// The spatial RSSR linkage: ground 0, input crank 1, coupler 2, output crank 3;
/// `R0-1 S1-2 S2-3 R3-0`.
///
/// `N = 4`, `J = 4`, `Σf = 1 + 3 + 3 + 1 = 8`, `c = 1`; spatial: `M = 6(4 − 1 − 4) + 8 = 2`. One of
/// the two is the coupler spinning about the line through its ball centres, which moves nothing
/// else: 1 idle freedom, effective mobility `2 − 1 = 1`.
pub fn rssr() -> Mechanism {
    use JointKind::{R, S};
    let mut m = Mechanism::new(
        "RSSR linkage",
        MotionSpace::Spatial,
        4,
        joints(&[(R, 0, 1), (S, 1, 2), (S, 2, 3), (R, 3, 0)]),
    );
    m.idle.push(Exception::new(
        1,
        "The coupler (body 2) can spin about the line through its two ball centres without moving \
         any other body.",
    ));
    m
}

/// The SCARA arm as an open RRPR chain: ground 0, links 1–4;
/// `R0-1 R1-2 P2-3 R3-4`.
///
/// `N = 5`, `J = 4`, `Σf = 4`, `c = 0`; spatial: `M = 6(5 − 1 − 4) + 4 = 4` (an open chain has as
/// many freedoms as its joints): x, y and z of the tool and its turn about the vertical.
pub fn scara() -> Mechanism {
    use JointKind::{P, R};
    let mut m = Mechanism::new(
        "SCARA arm (RRPR)",
        MotionSpace::Spatial,
        5,
        joints(&[(R, 0, 1), (R, 1, 2), (P, 2, 3), (R, 3, 4)]),
    );
    m.notes.push(
        "An open chain has no loops (c = 0), so M is just Σf: every joint is one freedom of the tool."
            .to_owned(),
    );
    m
}

/// The Stewart–Gough platform in its 6-UPS form: ground 0, platform 1, and six legs, each a
/// cylinder (body `2k`) on a universal joint at the base and a piston (body `2k + 1`) sliding in
/// it with a spherical joint on the platform.
///
/// `N = 2 + 12 = 14`, `J = 18` (6 U, 6 P, 6 S), `Σf = 6·2 + 6·1 + 6·3 = 36`, `c = 18 − 14 + 1 = 5`;
/// spatial: `M = 6(14 − 1 − 18) + 36 = 6` = `36 − 6·5`. No idle freedoms: the universal joint stops
/// each leg spinning about its own axis. (The 6-SPS variant gives `M = 12` with 6 idle leg spins.)
pub fn stewart_gough() -> Mechanism {
    use JointKind::{P, S, U};
    let mut list = Vec::new();
    for leg in 0..6 {
        let cylinder = 2 + 2 * leg;
        let piston = cylinder + 1;
        list.push((U, 0, cylinder));
        list.push((P, cylinder, piston));
        list.push((S, piston, 1));
    }
    let mut m = Mechanism::new(
        "Stewart–Gough platform (6-UPS)",
        MotionSpace::Spatial,
        14,
        joints(&list),
    );
    m.notes.push(
        "Each leg is modelled as two bodies (cylinder and piston); the six prismatic joints are \
         the actuators."
            .to_owned(),
    );
    m
}

/// The delta robot, modelled with three RSS legs whose parallelograms are two equal rods:
/// ground 0, platform 1, upper arms 2–4 (one revolute each on the base), and rods 5–10, two per
/// leg, each with a spherical joint on its upper arm and one on the platform.
///
/// `N = 11`, `J = 3 + 12 = 15` (3 R, 12 S), `Σf = 3 + 36 = 39`, `c = 15 − 11 + 1 = 5`; spatial:
/// `M = 6(11 − 1 − 15) + 39 = 9` = `39 − 6·5`. Six of these are idle (each rod spinning about the
/// line through its ball centres), so the effective mobility is `9 − 6 = 3`.
///
/// The model leaves out the small bars that join the rods of a parallelogram in Clavel's design
/// (they carry no load in the count). That the three remaining freedoms are translations — the
/// platform stays parallel to the base — follows from the parallelogram geometry, not from the
/// count.
pub fn delta() -> Mechanism {
    use JointKind::{R, S};
    let mut list = Vec::new();
    for leg in 0..3 {
        let arm = 2 + leg;
        list.push((R, 0, arm));
        for rod in [5 + 2 * leg, 6 + 2 * leg] {
            list.push((S, arm, rod));
            list.push((S, rod, 1));
        }
    }
    let mut m = Mechanism::new(
        "Delta robot (3 RSS parallelogram legs)",
        MotionSpace::Spatial,
        11,
        joints(&list),
    );
    m.idle.push(Exception::new(
        6,
        "Each of the six rods (bodies 5–10) can spin about the line through its two ball centres \
         without moving anything else.",
    ));
    m.notes.push(
        "Model: each parallelogram is two equal rods with a ball joint at each end; the short bars \
         that join them in a real delta are left out."
            .to_owned(),
    );
    m.notes.push(
        "The count says 3 freedoms; that they are the three translations of the platform (it stays \
         parallel to the base) comes from the parallelograms' geometry, which the count cannot see."
            .to_owned(),
    );
    m
}

/// The four-chain RPRP parallel mechanism of Homework 1 (Fig. 2.9 of the notes), in this model:
/// ground 0 (the base quadrilateral `A₁A₂A₃A₄`); for each chain `i = 1…4` a leg (body `i`) on a
/// revolute at `Aᵢ` and a slider (body `4 + i`) moved along the leg by the prismatic joint `qᵢ`;
/// the rod `B₁B₃` (body 9) on revolutes at `B₁` and `B₃`; the rod `B₂B₄` (body 10) on revolutes at
/// `B₂` and `B₄`; the moving platform (body 11) on one prismatic joint along each rod.
///
/// `N = 12`, `J = 4 R + 4 P + 4 R + 2 P = 14`, `Σf = 14`, `c = 14 − 12 + 1 = 3`; spatial:
/// `M = 6(12 − 1 − 14) + 14 = −4` = `14 − 6·3`.
///
/// The real mechanism moves with 3 freedoms (the translations of `P`, driven by `q₁, q₂, q₃`). The
/// count misses 7 redundant constraints: chains 1 and 3 with their rod form a loop whose revolute
/// axes are all parallel to x and whose prismatic axes are normal to them — a planar loop, which
/// has 3 independent closure equations, not 6 (3 redundant); the same holds for chains 2 and 4 about
/// z (3 more); and in the loop through the platform, two prismatic joints cannot turn the
/// platform, so of the three rotation equations only two are independent (1 more). With them
/// declared, `M_eff = −4 + 7 = 3`.
pub fn homework1_rprp() -> Mechanism {
    use JointKind::{P, R};
    let mut list = Vec::new();
    for i in 1..=4 {
        list.push((R, 0, i));
        list.push((P, i, 4 + i));
    }
    list.push((R, 5, 9));
    list.push((R, 7, 9));
    list.push((R, 6, 10));
    list.push((R, 8, 10));
    list.push((P, 9, 11));
    list.push((P, 10, 11));
    let mut m = Mechanism::new(
        "Homework 1: four-chain RPRP parallel mechanism",
        MotionSpace::Spatial,
        12,
        joints(&list),
    );
    m.redundant.push(Exception::new(
        3,
        "Chains 1 and 3 with the rod B1B3 form a planar loop (R axes parallel to x, P axes normal \
         to them): 3 independent closure equations instead of 6.",
    ));
    m.redundant.push(Exception::new(
        3,
        "Chains 2 and 4 with the rod B2B4 form a planar loop about z in the same way.",
    ));
    m.redundant.push(Exception::new(
        1,
        "Through the platform, the two prismatic joints only allow the rods' turns about x and \
         about z, so one rotation equation of that loop holds by itself.",
    ));
    m.notes.push(
        "Model: the notes' joints at A_i and B_i are the revolutes u_i; each leg is two bodies \
         (leg and slider, joined by the prismatic q_i); each rod is one body carrying the \
         platform through one prismatic joint."
            .to_owned(),
    );
    m.notes.push(
        "The plain spatial count (−4) says the chains lock each other; the real mechanism \
         translates its platform with 3 freedoms because of the parallel and perpendicular axes."
            .to_owned(),
    );
    m
}

/// The Bennett linkage: a spatial loop of four revolutes `R0-1 R1-2 R2-3 R3-0` whose link lengths
/// and twists satisfy Bennett's conditions.
///
/// `N = 4`, `J = 4`, `Σf = 4`, `c = 1`; spatial: `M = 6(4 − 1 − 4) + 4 = −2`, yet it moves with one
/// freedom: its geometry makes 3 of the 6 closure equations redundant, `M_eff = −2 + 3 = 1`. The
/// classic over-constrained mechanism.
pub fn bennett() -> Mechanism {
    use JointKind::R;
    let mut m = Mechanism::new(
        "Bennett linkage",
        MotionSpace::Spatial,
        4,
        joints(&[(R, 0, 1), (R, 1, 2), (R, 2, 3), (R, 3, 0)]),
    );
    m.redundant.push(Exception::new(
        3,
        "Opposite links have equal lengths and twists, with length/sin(twist) the same for both \
         pairs: 3 closure equations then hold by themselves.",
    ));
    m.notes.push(
        "The axes are skew, not parallel: this is a genuinely spatial loop that moves although the \
         count forbids it (over-constrained)."
            .to_owned(),
    );
    m
}

// ---- Random mechanisms --------------------------------------------------------------------------

/// A small deterministic generator (SplitMix64, the same pattern as the planning module's): the same
/// seed gives the same mechanism on every platform.
#[derive(Clone, Debug)]
struct SplitMix64(u64);

impl SplitMix64 {
    fn new(seed: u64) -> Self {
        Self(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0 … n − 1` (`n > 0`).
    fn below(&mut self, n: usize) -> usize {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "the product is below n · 2^64 >> 64, i.e. below n"
        )]
        let r = ((u128::from(self.next_u64()) * n as u128) >> 64) as usize;
        r
    }
}

/// A random small mechanism for exercises, the same for the same `seed`: planar (R and P pairs) or
/// spatial (all kinds but E, revolutes and sphericals more often), 3 to 8 bodies joined first by a
/// random spanning tree (so every body reaches the ground) and then by 0 to 3 more joints, each
/// closing one loop. No exceptions are declared.
///
/// Its counts follow `M = d(N − 1 − J) + Σ fᵢ` with `J = N − 1 + c`, `c ∈ 0..=3`.
///
/// ```
/// use rbot_core::mobility::{analyze, random_mechanism};
/// let m = random_mechanism(7);
/// assert_eq!(m, random_mechanism(7));
/// assert!((3..=8).contains(&m.bodies));
/// assert!(analyze(&m).is_ok());
/// ```
pub fn random_mechanism(seed: u64) -> Mechanism {
    use JointKind::{C, H, P, R, S, U};
    let mut rng = SplitMix64::new(seed);
    let space = if rng.below(2) == 0 {
        MotionSpace::Planar
    } else {
        MotionSpace::Spatial
    };
    let kinds: &[JointKind] = match space {
        MotionSpace::Planar => &[R, R, R, P],
        _ => &[R, R, P, H, C, U, S, S],
    };
    let kind = |rng: &mut SplitMix64| kinds[rng.below(kinds.len())];
    let bodies = 3 + rng.below(6);
    let mut list = Vec::new();
    for b in 1..bodies {
        let a = rng.below(b);
        let k = kind(&mut rng);
        // Either end first, so the list does not give the tree away.
        list.push(if rng.below(2) == 0 {
            (k, a, b)
        } else {
            (k, b, a)
        });
    }
    for _ in 0..rng.below(4) {
        let a = rng.below(bodies);
        let b = (a + 1 + rng.below(bodies - 1)) % bodies;
        let k = kind(&mut rng);
        list.push((k, a, b));
    }
    Mechanism::new(
        format!("Random mechanism (seed {seed})"),
        space,
        bodies,
        joints(&list),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn below_stays_in_range() {
        let mut r = SplitMix64::new(3);
        for n in 1..100 {
            assert!(r.below(n) < n, "below({n})");
        }
    }

    #[test]
    fn body_lists_read_well() {
        assert_eq!(body_list(&[3]), "body 3 is");
        assert_eq!(body_list(&[3, 4]), "bodies 3, 4 are");
        let many: Vec<usize> = (1..=10).collect();
        assert!(
            body_list(&many).ends_with(", … are"),
            "{}",
            body_list(&many)
        );
    }
}
