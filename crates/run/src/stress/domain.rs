//! The stress domain: the records `halfway stress` feeds the probe mode and the reference.
//!
//! A [`Domain`] is data (TOML; the built-in one is `src/stress/domain.toml`): lists of
//! distances, shininesses, angles, powers and colours, and a seed. [`Domain::records`] turns
//! it into [`Record`]s, region by region, each record labelled with the point of the model it
//! tests (`what`), so that a failure names the undefined point that caused it. The same
//! domain always gives the same records.

use rand::RngExt;
use rand_core::SeedableRng;
use rand_xorshift::XorShiftRng;
use serde::{Deserialize, Serialize};

use crate::reference::ShadingInputs;
use crate::scene::{Light, Material, Specular};

/// The built-in domain's text.
pub const BUILTIN: &str = include_str!("domain.toml");

/// What the records are built from. Every field is required: a domain file is complete.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// Seed of the random records, so a run is reproducible.
    pub seed: u64,
    /// Random light/material cases.
    pub random_cases: u32,
    /// Random records per case.
    pub random_records: u32,
    /// Light distances to probe.
    pub distances: Vec<f64>,
    /// Shininess values to probe.
    pub shininess: Vec<f64>,
    /// Angles between N and H to probe, in radians.
    pub half_angles: Vec<f64>,
    /// Light powers to probe.
    pub powers: Vec<f64>,
    /// Colour component values to probe.
    pub colours: Vec<f64>,
    /// Offsets in ulps around the special points.
    pub ulps: Vec<i32>,
}

/// One probe record: the fragment shader's varyings and the uniforms it is shaded under.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Record {
    /// The region of the domain (`light distance`, `normals`, ...).
    pub region: &'static str,
    /// The point of the model it tests, e.g. `L = -V: the half vector is zero`.
    pub what: String,
    /// The light the record is shaded under.
    pub light: Light,
    /// The material.
    pub material: Material,
    /// The fragment stage's varyings.
    pub inputs: ShadingInputs,
}

impl Record {
    /// How extreme the record is: the sum of |log10 |x|| over its non-zero numbers. The
    /// report shows, per failure mode, the record with the least (the one to paste in a test).
    pub fn size(&self) -> f64 {
        let l = &self.light;
        let m = &self.material;
        let i = &self.inputs;
        let numbers = l
            .position
            .iter()
            .chain(&l.color)
            .chain([&l.power, &l.specular_power, &m.shininess])
            .chain(&m.ambient)
            .chain(&m.diffuse)
            .chain(&m.specular)
            .chain(&i.normal_interp)
            .chain(&i.vert_pos);
        numbers
            .filter(|x| **x != 0.0)
            .map(|x| x.abs().log10().abs())
            .sum()
    }
}

/// The shaded point of the constructed regions: two units in front of the eye, so V = +Z.
const POINT: [f64; 3] = [0.0, 0.0, -2.0];
/// A normal that faces both the viewer and a light on the +X side.
const FACING: [f64; 3] = [0.6, 0.0, 0.8];

impl Domain {
    /// The built-in domain.
    pub fn builtin() -> Domain {
        Domain::from_toml("domain.toml", BUILTIN).expect("the built-in stress domain parses")
    }

    /// Reads a domain; errors carry the file and the span of the bad field.
    pub fn from_toml(file: &str, text: &str) -> Result<Domain, halfway::Diagnostic> {
        toml::from_str(text).map_err(|e| {
            let diag =
                halfway::Diagnostic::error(file, format!("invalid stress domain: {}", e.message()));
            match e.span() {
                Some(span) => diag.with_span(span),
                None => diag,
            }
        })
    }

    /// Every record, region by region, in a fixed order.
    pub fn records(&self) -> Vec<Record> {
        let mut out = Vec::new();
        self.light_distance(&mut out);
        self.viewer_distance(&mut out);
        geometry(&mut out, &self.ulps);
        normals(&mut out);
        self.shininess(&mut out);
        self.colours(&mut out);
        self.hlsl_powers(&mut out);
        self.random(&mut out);
        out
    }

    fn light_distance(&self, out: &mut Vec<Record>) {
        for &d in &self.distances {
            // Offsets in x and y only, so the distance survives the f32 upload at any scale.
            let light = Light {
                position: [0.8 * d, 0.6 * d, POINT[2]],
                ..Light::default()
            };
            for normal in [FACING, [0.8, 0.6, 1.0]] {
                out.push(Record {
                    region: "light distance",
                    what: format!("light at distance {d:e} from the point"),
                    light: light.clone(),
                    material: Material::default(),
                    inputs: ShadingInputs {
                        normal_interp: normal,
                        vert_pos: POINT,
                    },
                });
            }
        }
    }

    fn viewer_distance(&self, out: &mut Vec<Record>) {
        for &e in &self.distances {
            out.push(Record {
                region: "viewer distance",
                what: format!("viewer at distance {e:e} from the point"),
                light: Light {
                    position: [1.0, 0.0, -e],
                    ..Light::default()
                },
                material: Material::default(),
                inputs: ShadingInputs {
                    normal_interp: FACING,
                    vert_pos: [0.0, 0.0, -e],
                },
            });
        }
    }

    fn shininess(&self, out: &mut Vec<Record>) {
        for model in [Specular::BlinnPhong, Specular::Phong] {
            for &s in &self.shininess {
                let material = Material {
                    shininess: s,
                    specular_model: model,
                    ..Material::default()
                };
                // L = +X, V = +Z: H is at 45°; N turns from H by θ in the XZ plane.
                let light = Light {
                    position: [2.0, 0.0, POINT[2]],
                    ..Light::default()
                };
                for &theta in &self.half_angles {
                    let a = std::f64::consts::FRAC_PI_4 + theta;
                    out.push(Record {
                        region: "shininess",
                        what: format!(
                            "{} shininess {s:e}, N at {theta} rad from H",
                            match model {
                                Specular::BlinnPhong => "Blinn–Phong",
                                Specular::Phong => "Phong",
                            }
                        ),
                        light: light.clone(),
                        material: material.clone(),
                        inputs: ShadingInputs {
                            normal_interp: [a.sin(), 0.0, a.cos()],
                            vert_pos: POINT,
                        },
                    });
                }
            }
        }
    }

    fn colours(&self, out: &mut Vec<Record>) {
        for &p in &self.powers {
            for &c in &self.colours {
                let light = Light {
                    power: p,
                    specular_power: p,
                    color: [c; 3],
                    ..Light::default()
                };
                let material = Material {
                    diffuse: [c, 0.0, 0.0],
                    specular: [c; 3],
                    ..Material::default()
                };
                // A diffuse point and one in the highlight (N along H).
                for normal in [FACING, [0.19245, 0.19245, 0.96225]] {
                    out.push(Record {
                        region: "colours and powers",
                        what: format!("light power {p:e}, colours {c:e}"),
                        light: light.clone(),
                        material: material.clone(),
                        inputs: ShadingInputs {
                            normal_interp: normal,
                            vert_pos: POINT,
                        },
                    });
                }
            }
        }
    }

    /// The HLSL shader's separate diffuse and specular power (`PointLight.diffusePower`,
    /// `.specularPower`), every pair of different values of `powers`; the GLSL shaders have
    /// one power and read only the diffuse one.
    fn hlsl_powers(&self, out: &mut Vec<Record>) {
        for &p in &self.powers {
            for &q in self.powers.iter().filter(|q| **q != p) {
                let light = Light {
                    power: p,
                    specular_power: q,
                    ..Light::default()
                };
                for normal in [FACING, [0.19245, 0.19245, 0.96225]] {
                    out.push(Record {
                        region: "HLSL powers",
                        what: format!("diffuse power {p:e}, specular power {q:e}"),
                        light: light.clone(),
                        material: Material::default(),
                        inputs: ShadingInputs {
                            normal_interp: normal,
                            vert_pos: POINT,
                        },
                    });
                }
            }
        }
    }

    /// Log-uniform magnitudes 1e-20..1e20 in uniform directions, some normals zero.
    fn random(&self, out: &mut Vec<Record>) {
        let mut rng = XorShiftRng::seed_from_u64(self.seed);
        let vector = |rng: &mut XorShiftRng| {
            let z: f64 = rng.random_range(-1.0..=1.0);
            let phi: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let r = (1.0 - z * z).sqrt();
            let scale = 10f64.powf(rng.random_range(-20.0..=20.0));
            [r * phi.cos() * scale, r * phi.sin() * scale, z * scale]
        };
        for case in 0..self.random_cases {
            let shininess = if self.shininess.is_empty() {
                16.0
            } else {
                self.shininess[rng.random_range(0..self.shininess.len())]
            };
            let model = if rng.random_bool(0.5) {
                Specular::BlinnPhong
            } else {
                Specular::Phong
            };
            let light = Light {
                position: vector(&mut rng),
                ..Light::default()
            };
            let material = Material {
                shininess,
                specular_model: model,
                ..Material::default()
            };
            for _ in 0..self.random_records {
                let normal = if rng.random_bool(0.05) {
                    [0.0; 3]
                } else {
                    vector(&mut rng)
                };
                out.push(Record {
                    region: "random",
                    what: format!("random case {case} (seed {})", self.seed),
                    light: light.clone(),
                    material: material.clone(),
                    inputs: ShadingInputs {
                        normal_interp: normal,
                        vert_pos: vector(&mut rng),
                    },
                });
            }
        }
    }
}

/// The special configurations of L, V and N, each with its own light.
fn geometry(out: &mut Vec<Record>, ulps: &[i32]) {
    let mut push = |what: String, light: [f64; 3], normal: [f64; 3]| {
        out.push(Record {
            region: "geometry",
            what,
            light: Light {
                position: light,
                ..Light::default()
            },
            material: Material::default(),
            inputs: ShadingInputs {
                normal_interp: normal,
                vert_pos: POINT,
            },
        })
    };
    push(
        "L = -V: normalize(L + V) of the zero vector".into(),
        [0.0, 0.0, -3.0],
        [0.0, 0.0, -1.0],
    );
    push(
        "L = V: the light at the eye".into(),
        [0.0; 3],
        [0.0, 0.0, 1.0],
    );
    push(
        "N·L = 0 exactly".into(),
        [1.0, 0.0, POINT[2]],
        [0.0, 0.0, 1.0],
    );
    // The f32 spacing just below 2 is 2^-22.
    let ulp = 2f64.powi(-22);
    for &k in ulps {
        push(
            format!("N·L within {k} ULP of 0"),
            [1.0, 0.0, POINT[2] + f64::from(k) * ulp],
            [0.0, 0.0, 1.0],
        );
    }
    push(
        "grazing view: N·V = 0".into(),
        [1.0, 1.0, POINT[2]],
        [1.0, 0.0, 0.0],
    );
    push(
        "grazing view: N·V = 1e-7".into(),
        [1.0, 1.0, POINT[2]],
        [1.0, 0.0, 1e-7],
    );
}

/// Normals as interpolation and bad meshes deliver them, under the canonical light.
fn normals(out: &mut Vec<Record>) {
    let cases: [(&str, [f64; 3]); 8] = [
        ("zero normal: normalize(0)", [0.0; 3]),
        ("denormal normal (1e-40)", [1e-40, 0.0, 1e-40]),
        (
            "tiny normal (1e-20): dot(n, n) underflows",
            [1e-20, 0.0, 1e-20],
        ),
        ("huge normal (1e20): dot(n, n) overflows", [1e20, 0.0, 1e20]),
        ("largest f32 normal (3e38)", [3e38, 0.0, 3e38]),
        ("unnormalised normal (length 0.5)", [0.3, 0.0, 0.4]),
        ("unnormalised normal (length 3)", [1.8, 0.0, 2.4]),
        ("back-facing normal", [-0.6, 0.0, -0.8]),
    ];
    for (what, normal) in cases {
        out.push(Record {
            region: "normals",
            what: what.into(),
            light: Light::default(),
            material: Material::default(),
            inputs: ShadingInputs {
                normal_interp: normal,
                vert_pos: POINT,
            },
        });
    }
}
