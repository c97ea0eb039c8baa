//! A posed gripper, the object and contact markers as one scene, written as OBJ (groups:
//! `object`, one per link, `contacts`) or as binary glTF (`.glb`, one node per part, with
//! colours), so a grasp can be looked at in any 3-D viewer. Units: metres, object frame O.

use gltf::json;
use graspkit_geometry::Mesh;
use graspkit_gripper::Gripper;
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_mechanics::GraspContact;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use json::validation::Checked::Valid;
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

/// The collision geometry of link `l` in its own frame L (metres), as one part.
pub fn link_part(gripper: &Gripper, l: usize) -> ScenePart {
    let link = &gripper.links()[l];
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
        let offset = part.vertices.len() as u32;
        part.vertices.extend(v.into_iter().map(|p| c.X_LS * p));
        part.triangles.extend(
            t.into_iter()
                .map(|[a, b, c]| [a + offset, b + offset, c + offset]),
        );
    }
    part
}

/// The object's mesh as a part (in O).
pub fn object_part(object: &Mesh) -> ScenePart {
    ScenePart {
        name: "object".into(),
        vertices: object.vertices().to_vec(),
        triangles: object.triangles().to_vec(),
        rgba: OBJECT_RGBA,
    }
}

/// Poses of every part over time: `times` (seconds, increasing) and, per part, its pose
/// at each time.
pub struct Animation<'a> {
    pub times: &'a [f64],
    pub poses: &'a [Vec<Pose>],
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
        let mut parts = vec![object_part(object)];
        let poses = link_poses_in_object(gripper, X_OG, q);
        for (l, X_OL) in poses.iter().enumerate() {
            let mut part = link_part(gripper, l);
            for v in &mut part.vertices {
                *v = *X_OL * *v;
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
        self.glb(None)
    }

    /// Binary glTF of parts given in their own frames, each node moved by its poses over
    /// time (one linear translation and rotation channel per part): a recorded simulation
    /// to play in a viewer. Parts without triangles are kept as empty nodes so the pose
    /// tracks stay aligned with the parts.
    pub fn to_animated_glb(&self, animation: &Animation) -> Vec<u8> {
        self.glb(Some(animation))
    }

    fn glb(&self, animation: Option<&Animation>) -> Vec<u8> {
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
        for part in self.parts.iter() {
            if part.triangles.is_empty() {
                if animation.is_some() {
                    nodes.push(root.push(json::Node {
                        name: Some(part.name.clone()),
                        ..Default::default()
                    }));
                }
                continue;
            }
            let mesh = part_mesh(&mut root, &mut bin, buffer, part);
            nodes.push(root.push(json::Node {
                mesh: Some(mesh),
                name: Some(part.name.clone()),
                ..Default::default()
            }));
        }
        if let Some(a) = animation {
            add_animation(&mut root, &mut bin, buffer, &nodes, a);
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

/// The glTF mesh of one part: flat-shaded triangles (three vertices each, with the face
/// normal) and its colour, its data appended to `bin`.
fn part_mesh(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    buffer: json::Index<json::Buffer>,
    part: &ScenePart,
) -> json::Index<json::Mesh> {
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
    let flat = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
    let position = push_floats(
        root,
        bin,
        buffer,
        &Floats {
            data: &flat(&positions),
            type_: json::accessor::Type::Vec3,
            count: positions.len(),
            bounds: Some((min.to_vec(), max.to_vec())),
            vertex_attribute: true,
        },
    );
    let normal = push_floats(
        root,
        bin,
        buffer,
        &Floats {
            data: &flat(&normals),
            type_: json::accessor::Type::Vec3,
            count: normals.len(),
            bounds: None,
            vertex_attribute: true,
        },
    );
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
    root.push(json::Mesh {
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
    })
}

/// An accessor's f32 data: `count` elements of `type_`.
struct Floats<'a> {
    data: &'a [f32],
    type_: json::accessor::Type,
    count: usize,
    /// Per-component (min, max), required for positions and animation inputs.
    bounds: Option<(Vec<f32>, Vec<f32>)>,
    /// A vertex attribute (its buffer view targets ARRAY_BUFFER), not animation data.
    vertex_attribute: bool,
}

/// Appends `f.data` to `bin` with a buffer view and returns its accessor.
fn push_floats(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    buffer: json::Index<json::Buffer>,
    f: &Floats,
) -> json::Index<json::Accessor> {
    let offset = bin.len();
    for x in f.data {
        bin.extend_from_slice(&x.to_le_bytes());
    }
    let view = root.push(json::buffer::View {
        buffer,
        byte_length: json::validation::USize64::from(bin.len() - offset),
        byte_offset: Some(json::validation::USize64::from(offset)),
        byte_stride: None,
        name: None,
        target: f
            .vertex_attribute
            .then_some(Valid(json::buffer::Target::ArrayBuffer)),
        extensions: None,
        extras: Default::default(),
    });
    root.push(json::Accessor {
        buffer_view: Some(view),
        byte_offset: None,
        count: json::validation::USize64::from(f.count),
        component_type: Valid(json::accessor::GenericComponentType(
            json::accessor::ComponentType::F32,
        )),
        extensions: None,
        extras: Default::default(),
        type_: Valid(f.type_),
        min: f
            .bounds
            .as_ref()
            .map(|(lo, _)| json::Value::from(lo.clone())),
        max: f
            .bounds
            .as_ref()
            .map(|(_, hi)| json::Value::from(hi.clone())),
        name: None,
        normalized: false,
        sparse: None,
    })
}

/// One animation moving `nodes[i]` along `a.poses[i]`.
fn add_animation(
    root: &mut json::Root,
    bin: &mut Vec<u8>,
    buffer: json::Index<json::Buffer>,
    nodes: &[json::Index<json::Node>],
    a: &Animation,
) {
    let times: Vec<f32> = a.times.iter().map(|&t| t as f32).collect();
    if times.is_empty() {
        return;
    }
    let bounds = (times[0], times[times.len() - 1]);
    let input = push_floats(
        root,
        bin,
        buffer,
        &Floats {
            data: &times,
            type_: json::accessor::Type::Scalar,
            count: times.len(),
            bounds: Some((vec![bounds.0], vec![bounds.1])),
            vertex_attribute: false,
        },
    );
    let mut channels = Vec::new();
    let mut samplers = Vec::new();
    for (&node, poses) in nodes.iter().zip(a.poses) {
        if poses.len() != times.len() {
            continue;
        }
        let t: Vec<f32> = poses
            .iter()
            .flat_map(|p| [p.translation.x, p.translation.y, p.translation.z])
            .map(|x| x as f32)
            .collect();
        let r: Vec<f32> = poses
            .iter()
            .flat_map(|p| [p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w])
            .map(|x| x as f32)
            .collect();
        let n = poses.len();
        for (data, type_, path) in [
            (
                t,
                json::accessor::Type::Vec3,
                json::animation::Property::Translation,
            ),
            (
                r,
                json::accessor::Type::Vec4,
                json::animation::Property::Rotation,
            ),
        ] {
            let output = push_floats(
                root,
                bin,
                buffer,
                &Floats {
                    data: &data,
                    type_,
                    count: n,
                    bounds: None,
                    vertex_attribute: false,
                },
            );
            samplers.push(json::animation::Sampler {
                extensions: None,
                extras: Default::default(),
                input,
                interpolation: Valid(json::animation::Interpolation::Linear),
                output,
            });
            channels.push(json::animation::Channel {
                sampler: json::Index::new(samplers.len() as u32 - 1),
                target: json::animation::Target {
                    extensions: None,
                    extras: Default::default(),
                    node,
                    path: Valid(path),
                },
                extensions: None,
                extras: Default::default(),
            });
        }
        // The node starts where its track does.
        if let Some(p0) = poses.first()
            && let Some(nd) = root.nodes.get_mut(node.value())
        {
            nd.translation = Some([
                p0.translation.x as f32,
                p0.translation.y as f32,
                p0.translation.z as f32,
            ]);
            nd.rotation = Some(json::scene::UnitQuaternion([
                p0.rotation.x as f32,
                p0.rotation.y as f32,
                p0.rotation.z as f32,
                p0.rotation.w as f32,
            ]));
        }
    }
    root.push(json::Animation {
        extensions: None,
        extras: Default::default(),
        channels,
        name: Some("simulation".into()),
        samplers,
    });
}
