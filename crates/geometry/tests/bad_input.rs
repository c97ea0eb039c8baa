//! Hostile and malformed files: every one is a clear error, none a panic.

use graspkit_geometry::*;
use graspkit_spatial::Vec3;
use proptest::prelude::*;

fn binary_stl(tris: &[[[f32; 3]; 3]], declared: u32) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&declared.to_le_bytes());
    for t in tris {
        b.extend_from_slice(&[0u8; 12]);
        for v in t {
            for c in v {
                b.extend_from_slice(&c.to_le_bytes());
            }
        }
        b.extend_from_slice(&[0, 0]);
    }
    b
}

const TRI: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

fn err(bytes: &[u8], format: MeshFormat) -> String {
    match parse_mesh(bytes, format, "test-file") {
        Ok(m) => panic!("expected an error, got {} triangles", m.triangles().len()),
        Err(e) => {
            let s = e.to_string();
            assert!(
                s.starts_with("test-file"),
                "message must name the file: {s}"
            );
            s
        }
    }
}

#[test]
fn binary_stl_triangle_count_lies() {
    let ok = binary_stl(&[TRI, TRI], 2);
    assert_eq!(
        parse_mesh(&ok, MeshFormat::Stl, "x")
            .unwrap()
            .triangles()
            .len(),
        2
    );
    let e = err(&binary_stl(&[TRI, TRI], 1), MeshFormat::Stl);
    assert!(
        e.contains("header says 1 triangles") && e.contains("too small"),
        "{e}"
    );
    let e = err(&binary_stl(&[TRI], u32::MAX), MeshFormat::Stl);
    assert!(e.contains("4294967295") && e.contains("truncated"), "{e}");
    let e = err(&binary_stl(&[TRI, TRI], 2)[..150], MeshFormat::Stl);
    assert!(e.contains("needs 184 bytes"), "{e}");
    let e = err(&[0u8; 40], MeshFormat::Stl);
    assert!(e.contains("at least 84"), "{e}");
}

#[test]
fn non_finite_coordinates_are_rejected_in_every_format() {
    let e = err(
        &binary_stl(
            &[[[0.0, f32::NAN, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]],
            1,
        ),
        MeshFormat::Stl,
    );
    assert!(e.contains("triangle 0") && e.contains("non-finite"), "{e}");
    let ascii = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex inf 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    let e = err(ascii.as_bytes(), MeshFormat::Stl);
    assert!(e.contains("line 5") && e.contains("non-finite"), "{e}");
    let obj = "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n";
    let e = err(obj.as_bytes(), MeshFormat::Obj);
    assert!(e.contains("line 3"), "{e}");
    let ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n";
    // ply-rs-bw refuses the token itself, naming the line.
    let e = err(ply.as_bytes(), MeshFormat::Ply);
    assert!(e.contains("line 11"), "{e}");
    let mut binary = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
    for v in [0.0f32, 0.0, 0.0, 1.0, f32::NAN, 0.0, 0.0, 1.0, 0.0] {
        binary.extend_from_slice(&v.to_le_bytes());
    }
    binary.push(3);
    for i in 0i32..3 {
        binary.extend_from_slice(&i.to_le_bytes());
    }
    let e = err(&binary, MeshFormat::Ply);
    assert!(e.contains("vertex 1") && e.contains("not finite"), "{e}");
}

#[test]
fn indices_out_of_range_are_rejected() {
    let e = err(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", MeshFormat::Obj);
    assert!(e.contains("line 4") && e.contains("vertex 7"), "{e}");
    let ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n";
    let e = err(ply.as_bytes(), MeshFormat::Ply);
    assert!(e.contains("face 0") && e.contains("out of range"), "{e}");
    let ply_negative = ply.replace("3 0 1 9", "3 0 -1 2");
    let e = err(ply_negative.as_bytes(), MeshFormat::Ply);
    assert!(e.contains("-1"), "{e}");
    assert!(Mesh::new("m", vec![Vec3::ZERO; 3], vec![[0, 1, 3]]).is_err());
}

#[test]
fn empty_and_garbage_files_are_rejected() {
    for f in [MeshFormat::Stl, MeshFormat::Obj, MeshFormat::Ply] {
        assert!(err(b"", f).contains("empty"));
    }
    let e = err(b"solid empty\nendsolid empty\n", MeshFormat::Stl);
    assert!(e.contains("no triangles"), "{e}");
    assert!(err(b"# only a comment\n", MeshFormat::Obj).contains("no triangles"));
    let garbage: Vec<u8> = (0..1000u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    err(&garbage, MeshFormat::Stl);
    err(&garbage, MeshFormat::Obj);
    err(&garbage, MeshFormat::Ply);
    let e = err(
        b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
        MeshFormat::Stl,
    );
    assert!(e.contains("truncated"), "{e}");
}

#[test]
fn ply_header_promising_more_than_the_body_holds() {
    let ascii = "ply\nformat ascii 1.0\nelement vertex 30\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    err(ascii.as_bytes(), MeshFormat::Ply);
    let mut binary = b"ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
    for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        binary.extend_from_slice(&v.to_le_bytes());
    }
    err(&binary, MeshFormat::Ply);
    // A header whose list length byte promises 255 indices.
    let mut lying_list = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
    for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        lying_list.extend_from_slice(&v.to_le_bytes());
    }
    lying_list.push(255);
    lying_list.extend_from_slice(&0i32.to_le_bytes());
    err(&lying_list, MeshFormat::Ply);
}

#[test]
fn valid_binary_ply_loads() {
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n".to_vec();
    for v in [
        0.0f64, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0,
    ] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.push(4);
    for i in 0u32..4 {
        b.extend_from_slice(&i.to_le_bytes());
    }
    let m = parse_mesh(&b, MeshFormat::Ply, "quad.ply").unwrap();
    assert_eq!(m.triangles().len(), 2);
    assert!((m.area() - 1.0).abs() < 1e-15);
}

#[test]
fn only_degenerate_triangles_is_an_error() {
    let e = err(
        &binary_stl(
            &[
                [[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
                [[1.0; 3], [1.0; 3], [1.0; 3]],
            ],
            2,
        ),
        MeshFormat::Stl,
    );
    assert!(e.contains("degenerate"), "{e}");
}

#[test]
fn ascii_stl_without_a_solid_name_and_with_several_solids_loads() {
    let one = "solid\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid\n";
    let two = format!("{one}{}", one.replace("vertex 0 1 0", "vertex 0 0 1"));
    assert_eq!(
        parse_mesh(two.as_bytes(), MeshFormat::Stl, "x")
            .unwrap()
            .triangles()
            .len(),
        2
    );
}

#[test]
fn missing_file_names_the_path() {
    let e = load_mesh("/no/such/dir/mesh.stl").unwrap_err().to_string();
    assert!(e.contains("/no/such/dir/mesh.stl"), "{e}");
}

fn valid_files() -> Vec<(Vec<u8>, MeshFormat)> {
    let mesh = shapes::sphere(0.03, 8, 5);
    let obj = io::write_obj(&mesh).into_bytes();
    let stl = io::write_stl_binary(&mesh);
    let mut ascii = String::from("solid s\n");
    for t in 0..mesh.triangles().len() {
        ascii.push_str("facet normal 0 0 0\nouter loop\n");
        for c in mesh.corners(t) {
            ascii.push_str(&format!("vertex {} {} {}\n", c.x, c.y, c.z));
        }
        ascii.push_str("endloop\nendfacet\n");
    }
    ascii.push_str("endsolid s\n");
    let mut ply = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.vertices().len(),
        mesh.triangles().len()
    );
    for v in mesh.vertices() {
        ply.push_str(&format!("{} {} {}\n", v.x, v.y, v.z));
    }
    for [a, b, c] in mesh.triangles() {
        ply.push_str(&format!("3 {a} {b} {c}\n"));
    }
    vec![
        (obj, MeshFormat::Obj),
        (stl, MeshFormat::Stl),
        (ascii.into_bytes(), MeshFormat::Stl),
        (ply.into_bytes(), MeshFormat::Ply),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..2000)) {
        for f in [MeshFormat::Stl, MeshFormat::Obj, MeshFormat::Ply] {
            let _ = parse_mesh(&bytes, f, "fuzz");
        }
        let _ = MeshFormat::sniff(&bytes);
    }

    #[test]
    fn arbitrary_text_with_format_keywords_never_panics(
        lines in prop::collection::vec(
            prop_oneof![
                Just("v 0 0 0".to_string()), Just("f 1 2 3".to_string()), Just("f -1 -2 -3".to_string()),
                Just("vertex 1 2 3".to_string()), Just("facet normal 0 0 1".to_string()), Just("endfacet".to_string()),
                Just("element vertex 3".to_string()), Just("property float x".to_string()), Just("end_header".to_string()),
                "[ -~]{0,30}",
            ],
            0..40,
        ),
        head in prop_oneof![Just(""), Just("ply\nformat ascii 1.0\n"), Just("solid x\n")],
    ) {
        let text = format!("{head}{}", lines.join("\n"));
        for f in [MeshFormat::Stl, MeshFormat::Obj, MeshFormat::Ply] {
            let _ = parse_mesh(text.as_bytes(), f, "fuzz");
        }
    }

    #[test]
    fn truncated_or_corrupted_valid_files_never_panic(
        which in 0usize..4,
        cut in 0.0f64..1.0,
        flips in prop::collection::vec((0.0f64..1.0, any::<u8>()), 0..8),
    ) {
        let (mut bytes, f) = valid_files().swap_remove(which);
        for (pos, b) in flips {
            let i = (pos * bytes.len() as f64) as usize % bytes.len();
            bytes[i] = b;
        }
        let n = (cut * bytes.len() as f64) as usize;
        if let Ok(m) = parse_mesh(&bytes[..n], f, "fuzz") {
            prop_assert!(m.vertices().iter().all(|v| v.is_finite()));
            prop_assert!(!m.triangles().is_empty());
        }
    }
}

#[test]
fn unmodified_valid_files_load() {
    for (bytes, f) in valid_files() {
        let m = parse_mesh(&bytes, f, "valid").unwrap();
        assert!(validate(&m).watertight, "{f:?}");
    }
}
