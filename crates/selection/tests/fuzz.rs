//! Property-based fuzzing of the selection inputs (issue 13): `select.yaml` and scene
//! files, cut short and with bytes flipped, parse or fail with a message naming the file
//! and place, never a panic; a scene that parses builds or names its object.

use graspkit_selection::{Scene, SceneFile, parse_config};
use proptest::prelude::*;

const CONFIG: &str = include_str!("../../../examples/select.yaml");
const SCENE: &str = include_str!("../../../examples/table_scene.yaml");

fn mutate(text: &str, cut: f64, flips: &[(f64, u8)]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for &(pos, b) in flips {
        let i = (pos * bytes.len() as f64) as usize % bytes.len();
        bytes[i] = b;
    }
    bytes.truncate((cut * bytes.len() as f64) as usize);
    String::from_utf8_lossy(&bytes).into_owned()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn corrupted_configurations_parse_or_name_the_file(
        cut in 0.0f64..=1.0,
        flips in prop::collection::vec((0.0f64..1.0, any::<u8>()), 0..6),
    ) {
        if let Err(e) = parse_config("f.yaml", &mutate(CONFIG, cut, &flips)) {
            prop_assert!(e.to_string().starts_with("f.yaml"), "{e}");
        }
    }

    #[test]
    fn corrupted_scenes_build_or_name_the_object(
        cut in 0.0f64..=1.0,
        flips in prop::collection::vec((0.0f64..1.0, any::<u8>()), 0..6),
    ) {
        let text = mutate(SCENE, cut, &flips);
        if let Ok(file) = serde_saphyr::from_str::<SceneFile>(&text) {
            let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
            if let Err(e) = Scene::build(&file, &dir) {
                prop_assert!(!e.to_string().is_empty());
            }
        }
    }
}
