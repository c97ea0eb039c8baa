//! A posed gripper, the object and contact markers as one scene, written as OBJ (groups:
//! `object`, one per link, `contacts`) or as binary glTF (`.glb`, one node per part, with
//! colours), so a grasp can be looked at in any 3-D viewer. Units: metres, object frame O.

use crate::contacts::GraspContact;
use crate::kinematics::link_poses_in_object;
use crate::model::Gripper;
use gltf::json;
use graspkit_geometry::Mesh;
use graspkit_spatial::Vec3;
use json::validation::Checked::Valid;
use parry3d_f64::math::Pose;
use parry3d_f64::shape::{Shape, TypedShape};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// One named triangle mesh of the scene, in the object frame (metres), with an RGBA colour.
#[derive(Clone, Debug)]
pub struct ScenePart {
    pub name: String,
    pub vertices: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
    pub rgba: [f32; 4],
}

/// Object, gripper links and contact markers of one grasp, all in the object frame O.
#[derive(Clone, Debug, Default)]
pub struct GraspScene {
    pub parts: Vec<ScenePart>,
}

const OBJECT_RGBA: [f32; 4] = [0.75, 0.72, 0.65, 1.0];
const LINK_RGBA: [f32; 4] = [0.25, 0.45, 0.8, 1.0];
const CONTACT_RGBA: [f32; 4] = [0.9, 0.15, 0.1, 1.0];

/// Triangles of a collision shape in its own frame (round shapes at 24 segments).
fn shape_triangles(shape: &dyn Shape) -> Option<(Vec<Vec3>, Vec<[u32; 3]>)> {
    Some(match shape.as_typed_shape() {
        TypedShape::Cuboid(s) => s.to_trimesh(),
        TypedShape::Ball(s) => s.to_trimesh(24, 12),
        TypedShape::Cylinder(s) => s.to_trimesh(24),
        TypedShape::Capsule(s) => s.to_trimesh(24, 6),
        TypedShape::ConvexPolyhedron(s) => s.to_trimesh(),
        _ => return None,
    })
}

impl GraspScene {
    /// The object, each link of the gripper at `X_OG` with joints `q`, and a thin
    /// tetrahedron at each contact reaching 5 mm out of the surface against its normal.
    pub fn new(
        object: &Mesh,
        gripper: &Gripper,
        X_OG: &Pose,
        q: &[f64],
        contacts: &[GraspContact],
    ) -> GraspScene {
        let mut parts = vec![ScenePart {
            name: "object".into(),
            vertices: object.vertices().to_vec(),
            triangles: object.triangles().to_vec(),
            rgba: OBJECT_RGBA,
        }];
        let poses = link_poses_in_object(gripper, X_OG, q);
        for (l, link) in gripper.links.iter().enumerate() {
            let mut part = ScenePart {
                name: link.name.clone(),
                vertices: Vec::new(),
                triangles: Vec::new(),
                rgba: LINK_RGBA,
            };
            for c in &link.collision {
                let Some((v, t)) = shape_triangles(c.shape.as_ref()) else {
                    continue;
                };
                let X_OS = poses[l] * c.X_LS;
                let offset = part.vertices.len() as u32;
                part.vertices.extend(v.into_iter().map(|p| X_OS * p));
                part.triangles.extend(
                    t.into_iter()
                        .map(|[a, b, c]| [a + offset, b + offset, c + offset]),
                );
            }
            if !part.triangles.is_empty() {
                parts.push(part);
            }
        }
        let mut markers = ScenePart {
            name: "contacts".into(),
            vertices: Vec::new(),
            triangles: Vec::new(),
            rgba: CONTACT_RGBA,
        };
        for c in contacts {
            let (t1, t2) = graspkit_quality::tangent_basis(c.normal);
            let tail = c.point - 0.005 * c.normal;
            let o = markers.vertices.len() as u32;
            markers.vertices.extend([
                c.point,
                tail + 0.001 * t1,
                tail - 0.0005 * t1 + 0.00087 * t2,
                tail - 0.0005 * t1 - 0.00087 * t2,
            ]);
            markers.triangles.extend([
                [o, o + 1, o + 2],
                [o, o + 2, o + 3],
                [o, o + 3, o + 1],
                [o + 1, o + 3, o + 2],
            ]);
        }
        if !markers.triangles.is_empty() {
            parts.push(markers);
        }
        GraspScene { parts }
    }

    /// Wavefront OBJ text, one group per part (colours are not kept).
    pub fn to_obj(&self) -> String {
        let mut s = String::from("# graspkit grasp scene; units: metres, object frame O\n");
        let mut base = 1u32;
        for p in &self.parts {
            let _ = writeln!(s, "g {}", p.name);
            for v in &p.vertices {
                let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
            }
            for [a, b, c] in &p.triangles {
                let _ = writeln!(s, "f {} {} {}", a + base, b + base, c + base);
            }
            base += p.vertices.len() as u32;
        }
        s
    }

    /// Binary glTF 2.0: one mesh node per part with flat normals and a coloured material
    /// (glTF is y-up; the object frame is kept as is, so z-up viewers show it upright).
    pub fn to_glb(&self) -> Vec<u8> {
        // Flat shading: every triangle gets its own three vertices and face normal, as
        // glTF has no face normals and smooth normals would blur box edges.
        let mut bin: Vec<u8> = Vec::new();
        let mut root = json::Root {
            asset: json::Asset {
                generator: Some(format!("graspkit {}", env!("CARGO_PKG_VERSION"))),
                ..Default::default()
            },
            ..Default::default()
        };
        let buffer = root.push(json::Buffer {
            byte_length: json::validation::USize64(0),
            name: None,
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        let mut nodes = Vec::new();
        for part in self.parts.iter().filter(|p| !p.triangles.is_empty()) {
            let mut positions: Vec<[f32; 3]> = Vec::with_capacity(3 * part.triangles.len());
            let mut normals: Vec<[f32; 3]> = Vec::with_capacity(3 * part.triangles.len());
            for t in &part.triangles {
                let [a, b, c] = t.map(|i| part.vertices[i as usize]);
                let n = (b - a).cross(c - a).normalize_or_zero();
                for p in [a, b, c] {
                    positions.push([p.x as f32, p.y as f32, p.z as f32]);
                    normals.push([n.x as f32, n.y as f32, n.z as f32]);
                }
            }
            let (min, max) = positions.iter().fold(
                ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]),
                |(mut lo, mut hi), p| {
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                    (lo, hi)
                },
            );
            let mut accessor = |root: &mut json::Root, data: &[[f32; 3]], bounds: bool| {
                let offset = bin.len();
                for v in data {
                    for x in v {
                        bin.extend_from_slice(&x.to_le_bytes());
                    }
                }
                let view = root.push(json::buffer::View {
                    buffer,
                    byte_length: json::validation::USize64::from(bin.len() - offset),
                    byte_offset: Some(json::validation::USize64::from(offset)),
                    byte_stride: None,
                    name: None,
                    target: Some(Valid(json::buffer::Target::ArrayBuffer)),
                    extensions: None,
                    extras: Default::default(),
                });
                root.push(json::Accessor {
                    buffer_view: Some(view),
                    byte_offset: None,
                    count: json::validation::USize64::from(data.len()),
                    component_type: Valid(json::accessor::GenericComponentType(
                        json::accessor::ComponentType::F32,
                    )),
                    extensions: None,
                    extras: Default::default(),
                    type_: Valid(json::accessor::Type::Vec3),
                    min: bounds.then(|| json::Value::from(min.to_vec())),
                    max: bounds.then(|| json::Value::from(max.to_vec())),
                    name: None,
                    normalized: false,
                    sparse: None,
                })
            };
            let position = accessor(&mut root, &positions, true);
            let normal = accessor(&mut root, &normals, false);
            let material = root.push(json::Material {
                name: Some(part.name.clone()),
                double_sided: true,
                pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                    base_color_factor: json::material::PbrBaseColorFactor(part.rgba),
                    metallic_factor: json::material::StrengthFactor(0.0),
                    roughness_factor: json::material::StrengthFactor(0.8),
                    ..Default::default()
                },
                ..Default::default()
            });
            let mesh = root.push(json::Mesh {
                extensions: None,
                extras: Default::default(),
                name: Some(part.name.clone()),
                primitives: vec![json::mesh::Primitive {
                    attributes: BTreeMap::from([
                        (Valid(json::mesh::Semantic::Positions), position),
                        (Valid(json::mesh::Semantic::Normals), normal),
                    ]),
                    extensions: None,
                    extras: Default::default(),
                    indices: None,
                    material: Some(material),
                    mode: Valid(json::mesh::Mode::Triangles),
                    targets: None,
                }],
                weights: None,
            });
            nodes.push(root.push(json::Node {
                mesh: Some(mesh),
                name: Some(part.name.clone()),
                ..Default::default()
            }));
        }
        root.buffers[0].byte_length = json::validation::USize64::from(bin.len());
        let scene = root.push(json::Scene {
            extensions: None,
            extras: Default::default(),
            name: Some("grasp".into()),
            nodes,
        });
        root.scene = Some(scene);
        // Serialising our own in-memory structures cannot fail.
        let json_text = json::serialize::to_vec(&root).expect("glTF JSON serialises");
        let glb = gltf::binary::Glb {
            header: gltf::binary::Header {
                magic: *b"glTF",
                version: 2,
                length: 0, // to_vec computes the real length
            },
            json: json_text.into(),
            bin: Some(bin.into()),
        };
        glb.to_vec().expect("GLB of in-memory data serialises")
    }
}
