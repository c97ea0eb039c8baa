//! What a selection request may make the process read: everything the local user can
//! (`graspkit select`), or only what a service's operator configured (`graspkit serve`).
//!
//! A service's clients are not trusted: a scene mesh path is resolved inside the
//! operator's mesh folder only (relative, no `..`, canonicalised, no symlink leaving the
//! folder, regular files, a size cap), and a gripper is a built-in or one the operator
//! loaded at start. Every refusal of a path reads the same whether or not the file exists,
//! so a client cannot probe the server's file system.

use crate::error::{Error, Result};
use crate::gripper::{BUILTIN_NAMES, GripperRef, builtin_gripper, resolve_gripper};
use graspkit_geometry::{Mesh, MeshError};
use graspkit_gripper::Gripper;
use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

/// Limits on one request to a service.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RequestLimits {
    /// Largest `top`.
    pub max_top: usize,
    /// Most scene objects.
    pub max_scene_objects: usize,
    /// Largest scene mesh file, bytes.
    pub max_mesh_bytes: u64,
    /// Most bytes of mesh files one request's scene may read in all.
    pub max_scene_mesh_bytes: u64,
}

impl Default for RequestLimits {
    /// `top` ≤ 100, 64 scene objects, 16 MiB meshes and 64 MiB in all: a cluttered
    /// shelf has tens of obstacles, and a 16 MiB mesh (330k triangles) builds its BVH in
    /// well under a second; 64 such meshes in one request would take tens of seconds.
    fn default() -> Self {
        RequestLimits {
            max_top: 100,
            max_scene_objects: 64,
            max_mesh_bytes: 16 << 20,
            max_scene_mesh_bytes: 64 << 20,
        }
    }
}

/// What a service's operator allows its clients to name.
#[derive(Clone, Default)]
pub struct ServicePolicy {
    /// The folder scene mesh paths are relative to (canonical); `None`: scenes may hold
    /// boxes and cylinders only.
    pub mesh_dir: Option<PathBuf>,
    /// URDF grippers the operator loaded, by gripper name, beside the built-ins.
    pub grippers: BTreeMap<String, Gripper>,
    pub limits: RequestLimits,
}

impl ServicePolicy {
    /// A policy with `mesh_dir` (checked to be a folder, made canonical) and the URDF
    /// grippers `urdfs` (each with its sidecar beside it), loaded now.
    pub fn new(
        mesh_dir: Option<&Path>,
        urdfs: &[PathBuf],
        limits: RequestLimits,
    ) -> Result<ServicePolicy> {
        let mesh_dir = mesh_dir.map(mesh_folder).transpose()?;
        let mut grippers = BTreeMap::new();
        for path in urdfs {
            let r = GripperRef::named(&path.display().to_string());
            let g = resolve_gripper(&r)?;
            if BUILTIN_NAMES.contains(&g.name()) {
                return Err(Error::bad_input(format!(
                    "{}: the gripper is named '{}', like a built-in one; rename its robot",
                    path.display(),
                    g.name()
                )));
            }
            grippers.insert(g.name().to_string(), g);
        }
        Ok(ServicePolicy {
            mesh_dir,
            grippers,
            limits,
        })
    }

    /// The names a client may give as `gripper`.
    pub fn gripper_names(&self) -> Vec<&str> {
        BUILTIN_NAMES
            .iter()
            .copied()
            .chain(self.grippers.keys().map(String::as_str))
            .collect()
    }

    /// The gripper `name` means: a built-in or a configured one. No file is looked at.
    pub fn gripper(&self, name: &str) -> Result<Gripper> {
        if let Some(g) = builtin_gripper(name) {
            return Ok(g);
        }
        self.grippers.get(name).cloned().ok_or_else(|| {
            Error::bad_input(format!(
                "unknown gripper '{name}': this service offers {}",
                self.gripper_names().join(", ")
            ))
        })
    }

    /// Reads the scene mesh `path` (as the client wrote it) from the mesh folder, taking
    /// its size from `budget` (the bytes the request's scene may still read). Errors name
    /// `path`, never the folder.
    pub fn mesh(
        &self,
        path: &str,
        budget: &std::cell::Cell<u64>,
    ) -> std::result::Result<Mesh, MeshError> {
        let Some(root) = &self.mesh_dir else {
            return Err(MeshError::invalid(
                path,
                "this service reads no mesh files (it was started without --mesh-dir); use a box or a cylinder",
            ));
        };
        let file = confined(root, path).ok_or_else(|| {
            MeshError::invalid(
                path,
                "not a mesh file in the service's mesh folder (give a path relative to it, without '..')",
            )
        })?;
        let size = std::fs::metadata(&file).map_or(0, |m| m.len());
        if size > budget.get() && size <= self.limits.max_mesh_bytes {
            return Err(MeshError::invalid(
                path,
                format!(
                    "the scene's meshes exceed this service's total of {} bytes",
                    self.limits.max_scene_mesh_bytes
                ),
            ));
        }
        budget.set(budget.get().saturating_sub(size));
        graspkit_geometry::io::load_mesh_named(&file, path, self.limits.max_mesh_bytes)
    }
}

/// The operator's `--mesh-dir`, canonical, checked to be a folder.
pub(crate) fn mesh_folder(d: &Path) -> Result<PathBuf> {
    let canonical = d
        .canonicalize()
        .map_err(|e| Error::bad_input(format!("--mesh-dir {}: {e}", d.display())))?;
    if !canonical.is_dir() {
        return Err(Error::bad_input(format!(
            "--mesh-dir {}: not a folder",
            d.display()
        )));
    }
    Ok(canonical)
}

/// `root/rel`, if it is a regular file inside `root` once every symlink is resolved; `rel`
/// must be relative and free of `..`. The same `None` for a missing file, an escape and a
/// device, so the answer tells nothing about what lies outside the folder.
pub(crate) fn confined(root: &Path, rel: &str) -> Option<PathBuf> {
    let rel_path = Path::new(rel);
    let plain = !rel.is_empty()
        && !rel.contains('\0')
        && rel_path
            .components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
    if !plain {
        return None;
    }
    let canonical = root.join(rel_path).canonicalize().ok()?;
    let regular = std::fs::metadata(&canonical).ok()?.is_file();
    (canonical.starts_with(root) && regular).then_some(canonical)
}

/// Who is asking: the local user, or a client of a service with the operator's policy.
#[derive(Clone, Default)]
pub enum Access {
    /// Scene mesh paths relative to the scene's folder, any built-in name or URDF path.
    #[default]
    Local,
    /// Only what the policy allows, within its limits.
    Service(ServicePolicy),
}

impl Access {
    /// The gripper a request names.
    pub fn gripper(&self, name: &str) -> Result<Gripper> {
        match self {
            Access::Local => resolve_gripper(&GripperRef::named(name)),
            Access::Service(p) => p.gripper(name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder_with_mesh() -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join("meshes");
        std::fs::create_dir(&root).unwrap();
        let cube = graspkit_geometry::shapes::cuboid(graspkit_spatial::Vec3::splat(0.1));
        graspkit_geometry::write_mesh(&cube, root.join("cube.stl")).unwrap();
        std::fs::create_dir(root.join("sub")).unwrap();
        graspkit_geometry::write_mesh(&cube, root.join("sub/cube.stl")).unwrap();
        graspkit_geometry::write_mesh(&cube, dir.path().join("outside.stl")).unwrap();
        (dir, root)
    }

    fn plenty() -> std::cell::Cell<u64> {
        std::cell::Cell::new(u64::MAX)
    }

    fn policy(root: &Path) -> ServicePolicy {
        ServicePolicy::new(Some(root), &[], RequestLimits::default()).unwrap()
    }

    #[test]
    fn meshes_inside_the_folder_load_and_every_escape_reads_the_same() {
        let (dir, root) = folder_with_mesh();
        let p = policy(&root);
        assert!(p.mesh("cube.stl", &plenty()).is_ok());
        assert!(p.mesh("./sub/cube.stl", &plenty()).is_ok());
        let outside = dir.path().join("outside.stl");
        #[cfg(unix)]
        std::os::unix::fs::symlink(&outside, root.join("link.stl")).unwrap();
        let refusals: Vec<String> = [
            "../outside.stl",
            "../missing.stl",
            outside.to_str().unwrap(),
            "/etc/passwd",
            "/no/such/file",
            "sub/../../outside.stl",
            "missing.stl",
            "link.stl",
            "sub",
            "",
        ]
        .iter()
        .map(|path| {
            let e = p.mesh(path, &plenty()).unwrap_err().to_string();
            assert!(!e.contains(root.to_str().unwrap()), "{e}");
            e.replacen(path, "PATH", 1)
        })
        .collect();
        for r in &refusals {
            assert_eq!(r, &refusals[0]);
        }
        assert!(refusals[0].contains("not a mesh file in the service's mesh folder"));
    }

    #[test]
    fn a_mesh_over_the_size_cap_is_refused_naming_the_limit() {
        let (_dir, root) = folder_with_mesh();
        let mut p = policy(&root);
        p.limits.max_mesh_bytes = 100;
        let e = p.mesh("cube.stl", &plenty()).unwrap_err().to_string();
        assert!(e.starts_with("cube.stl: "), "{e}");
        assert!(e.contains("limit of 100 bytes"), "{e}");
    }

    #[test]
    fn a_scene_stops_reading_once_its_total_is_spent() {
        let (_dir, root) = folder_with_mesh();
        let p = policy(&root);
        let size = std::fs::metadata(root.join("cube.stl")).unwrap().len();
        let budget = std::cell::Cell::new(2 * size);
        assert!(p.mesh("cube.stl", &budget).is_ok());
        assert!(p.mesh("sub/cube.stl", &budget).is_ok());
        let e = p.mesh("cube.stl", &budget).unwrap_err().to_string();
        assert!(e.contains("exceed this service's total"), "{e}");
    }

    #[test]
    fn without_a_mesh_folder_no_file_is_read() {
        let p = ServicePolicy::default();
        let e = p.mesh("cube.stl", &plenty()).unwrap_err().to_string();
        assert!(e.contains("reads no mesh files"), "{e}");
    }

    #[test]
    fn grippers_are_built_ins_or_configured_never_paths() {
        let p = ServicePolicy::default();
        assert_eq!(p.gripper("robotiq-2f85").unwrap().name(), "robotiq-2f85");
        for name in ["/etc/passwd.urdf", "/no/such.urdf", "../x.urdf", "nope"] {
            let Err(e) = p.gripper(name) else {
                panic!("{name} was accepted");
            };
            assert_eq!(e.kind(), crate::ErrorKind::BadInput);
            assert!(
                e.to_string().contains("this service offers robotiq-2f85"),
                "{e}"
            );
        }
    }
}
