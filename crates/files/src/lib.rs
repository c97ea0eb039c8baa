//! Reading and writing the files a user names.
//!
//! Reads open regular files only and stop at a size limit, so a hostile or mistaken path
//! (`/dev/zero`, a FIFO, a 50 GB file) fails at once with a message instead of blocking or
//! exhausting memory. Writes are atomic and durable. The standard library has the
//! pieces but no bounded, regular-files-only read, and every loader needs the same one.

use std::io::{self, Read, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

mod xml;
pub use xml::{MAX_XML_DEPTH, XmlDepthError, check_xml_depth};

/// The read limit when nothing sets one: larger than any scanned object or hand model
/// we know of (a 128 MiB binary STL is 2.7 M triangles), small enough that parsing the
/// largest allowed file stays well under 1 GiB.
pub const DEFAULT_MAX_BYTES: u64 = 128 << 20;

/// The environment variable that sets the read limit, in bytes.
pub const MAX_BYTES_ENV: &str = "GRASPKIT_MAX_FILE_BYTES";

/// 0 = not set yet (read the environment on first use).
static MAX_BYTES: AtomicU64 = AtomicU64::new(0);

/// The largest file [`read`] accepts, in bytes: [`set_max_bytes`], else
/// `GRASPKIT_MAX_FILE_BYTES`, else [`DEFAULT_MAX_BYTES`].
pub fn max_bytes() -> u64 {
    match MAX_BYTES.load(Ordering::Relaxed) {
        0 => {
            let n = std::env::var(MAX_BYTES_ENV)
                .ok()
                .and_then(|v| v.trim().parse::<u64>().ok())
                .filter(|&n| n > 0)
                .unwrap_or(DEFAULT_MAX_BYTES);
            MAX_BYTES.store(n, Ordering::Relaxed);
            n
        }
        n => n,
    }
}

/// Sets the read limit for the whole process (the CLI's `--max-file-size`). 0 is taken
/// as 1 byte.
pub fn set_max_bytes(n: u64) {
    MAX_BYTES.store(n.max(1), Ordering::Relaxed);
}

fn invalid(message: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, message)
}

/// What kind of non-regular file `t` is, for messages.
fn describe(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a folder"
    } else {
        "something else"
    }
}

/// Fails unless `path` is (a symlink to) a regular file. Checked before opening: opening a
/// FIFO for reading blocks until a writer appears. Messages do not repeat the path (the
/// caller names the file).
pub fn check_regular(path: &Path) -> io::Result<std::fs::Metadata> {
    let meta = std::fs::metadata(path)?;
    if meta.is_file() {
        Ok(meta)
    } else {
        Err(invalid(format!(
            "{}, not a regular file",
            describe(meta.file_type())
        )))
    }
}

fn too_large(size: u64, limit: u64) -> io::Error {
    invalid(format!(
        "the file is larger than the limit of {limit} bytes ({size} bytes or more); \
         raise it with {MAX_BYTES_ENV} or graspkit --max-file-size"
    ))
}

/// Opens a regular file for reading without blocking on a FIFO swapped in after the check.
fn open_regular(path: &Path) -> io::Result<std::fs::File> {
    check_regular(path)?;
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        // O_NONBLOCK: opening a FIFO put in place between the check and the open returns
        // at once; the handle's own type is checked next.
        options.custom_flags(0o4000);
    }
    let file = options.open(path)?;
    let t = file.metadata()?.file_type();
    if !t.is_file() {
        return Err(invalid(format!("{}, not a regular file", describe(t))));
    }
    Ok(file)
}

/// Reads a whole regular file of at most [`max_bytes`] bytes.
pub fn read(path: &Path) -> io::Result<Vec<u8>> {
    read_limited(path, max_bytes())
}

/// Reads a whole regular file of at most `limit` bytes.
pub fn read_limited(path: &Path, limit: u64) -> io::Result<Vec<u8>> {
    let file = open_regular(path)?;
    let size = file.metadata()?.len();
    if size > limit {
        return Err(too_large(size, limit));
    }
    let mut bytes = Vec::with_capacity(size as usize);
    // The size can change after the stat (a growing file): read one byte past the limit
    // to notice.
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64, limit));
    }
    Ok(bytes)
}

/// Reads a whole regular UTF-8 text file of at most [`max_bytes`] bytes.
pub fn read_to_string(path: &Path) -> io::Result<String> {
    String::from_utf8(read(path)?).map_err(|e| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// Writes `bytes` to a temporary sibling of `path`, syncs it, renames it into place and
/// syncs the folder, so readers see the old file or the new one and a crash after the
/// call returns keeps the new one. The file gets the permissions `File::create` would
/// give (the umask applies), not a temporary file's private 0600.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if path.file_name().is_none() {
        return Err(invalid("the path has no file name".into()));
    }
    let mut builder = tempfile::Builder::new();
    builder.prefix(".graspkit-");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir)?;
    tmp.write_all(bytes)?;
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    sync_dir(dir)
}

/// Makes a rename in `dir` durable.
fn sync_dir(dir: &Path) -> io::Result<()> {
    #[cfg(unix)]
    {
        std::fs::File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_regular_file_and_refuses_one_over_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        std::fs::write(&p, b"hello").unwrap();
        assert_eq!(read_limited(&p, 5).unwrap(), b"hello");
        let e = read_limited(&p, 4).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
        assert!(e.to_string().contains("limit of 4 bytes"), "{e}");
        assert!(e.to_string().contains(MAX_BYTES_ENV), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn refuses_devices_folders_and_fifos_without_blocking() {
        let e = read(Path::new("/dev/zero")).unwrap_err();
        assert!(e.to_string().contains("a character device"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let e = read(dir.path()).unwrap_err();
        assert!(e.to_string().contains("a folder"), "{e}");
        let fifo = dir.path().join("pipe");
        let status = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(status.success());
        // Without the check this blocks forever (no writer ever opens the pipe).
        let e = read(&fifo).unwrap_err();
        assert!(e.to_string().contains("FIFO"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn follows_symlinks_to_regular_files() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        std::fs::write(&p, b"x").unwrap();
        let l = dir.path().join("link.txt");
        std::os::unix::fs::symlink(&p, &l).unwrap();
        assert_eq!(read(&l).unwrap(), b"x");
    }

    #[test]
    fn text_that_is_not_utf8_names_the_offset() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        std::fs::write(&p, b"ab\xffcd").unwrap();
        let e = read_to_string(&p).unwrap_err();
        assert!(e.to_string().contains("offset 2"), "{e}");
    }

    #[test]
    fn atomic_write_replaces_the_file_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.json");
        write_atomically(&p, b"one").unwrap();
        write_atomically(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1);
        assert!(write_atomically(&dir.path().join("missing/out.json"), b"x").is_err());
    }
}
