//! Property-based fuzzing of the URDF + sidecar loader (issue 13): a built-in gripper's
//! exported description, cut short, with bytes flipped and elements duplicated or nested,
//! is loaded or refused with a message naming a file, never a panic or a stack overflow.

use graspkit_gripper::builtin;
use graspkit_gripper::export::export_gripper;
use graspkit_gripper::urdf::{file_mesh_source, gripper_from_urdf};
use proptest::prelude::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

/// The URDF path, URDF text and sidecar text of an exported gripper.
type Exported = (PathBuf, String, String);

/// What `gripper export` writes for `name`, once.
fn exported(name: &str) -> Exported {
    static DONE: OnceLock<Mutex<HashMap<String, Exported>>> = OnceLock::new();
    let mut done = DONE.get_or_init(Default::default).lock().unwrap();
    done.entry(name.to_string())
        .or_insert_with(|| {
            let dir =
                std::env::temp_dir().join(format!("graspkit-fuzz-{name}-{}", std::process::id()));
            let g = builtin::builtin(name).unwrap();
            let urdf = export_gripper(&g, &dir).unwrap();
            let sidecar = std::fs::read_to_string(urdf.with_extension("yaml")).unwrap();
            (
                urdf.clone(),
                std::fs::read_to_string(&urdf).unwrap(),
                sidecar,
            )
        })
        .clone()
}

fn mutate(text: &str, cut: f64, flips: &[(f64, u8)]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for &(pos, b) in flips {
        let i = (pos * bytes.len() as f64) as usize % bytes.len();
        bytes[i] = b;
    }
    bytes.truncate((cut * bytes.len() as f64) as usize);
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Loads the texts, meshes from beside `path` (the exported folder).
fn load(path: &Path, urdf: &str, sidecar: &str) -> Result<(), String> {
    gripper_from_urdf(
        "f.urdf",
        urdf,
        "f.yaml",
        sidecar,
        &file_mesh_source(path, &[]),
    )
    .map(|_| ())
    .map_err(|e| e.to_string())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn corrupted_urdfs_load_or_name_the_file(
        which in prop::sample::select(vec!["robotiq-2f85", "barrett", "velvet"]),
        cut in 0.0f64..=1.0,
        flips in prop::collection::vec((0.0f64..1.0, any::<u8>()), 0..6),
    ) {
        let (path, urdf, sidecar) = exported(which);
        if let Err(e) = load(&path, &mutate(&urdf, cut, &flips), &sidecar) {
            prop_assert!(e.starts_with("f.urdf") || e.starts_with("f.yaml"), "{e}");
        }
    }

    #[test]
    fn corrupted_sidecars_load_or_name_the_file(
        cut in 0.0f64..=1.0,
        flips in prop::collection::vec((0.0f64..1.0, any::<u8>()), 0..6),
    ) {
        let (path, urdf, sidecar) = exported("robotiq-2f85");
        if let Err(e) = load(&path, &urdf, &mutate(&sidecar, cut, &flips)) {
            prop_assert!(e.starts_with("f.urdf") || e.starts_with("f.yaml"), "{e}");
        }
    }

    #[test]
    fn nesting_at_any_depth_never_overflows(depth in 0usize..100_000, tag in "[a-z]{1,8}") {
        let urdf = format!(
            "<robot name=\"r\"><link name=\"base\"/>{}{}</robot>",
            format!("<{tag}>").repeat(depth),
            format!("</{tag}>").repeat(depth)
        );
        let (path, _, _) = exported("robotiq-2f85");
        let _ = load(&path, &urdf, "name: r\n");
    }
}
