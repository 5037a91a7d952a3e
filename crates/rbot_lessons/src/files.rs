//! Files a student drops on the window (a URDF file, a grid map): read natively at once, and on the
//! web asynchronously (browsers only read files that way), then handed to the lesson on a later
//! frame. Reads are bounded to [`MAX_FILE_BYTES`]; anything larger is an error, not a hang.

use std::sync::{Arc, Mutex};

/// The largest file a lesson reads, bytes (5 MB).
pub const MAX_FILE_BYTES: usize = 5 * 1024 * 1024;

/// A file that was read (or failed to read): its name and its bytes or the reason.
pub type ReadFile = (String, Result<Vec<u8>, String>);

/// Where dropped files arrive once read. Cloning shares the inbox.
#[derive(Clone, Default)]
pub struct FileInbox(Arc<Mutex<Vec<ReadFile>>>);

impl std::fmt::Debug for FileInbox {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("FileInbox")
    }
}

impl FileInbox {
    /// Starts reading the files dropped on the window this frame.
    pub fn collect_dropped(&self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for file in dropped {
            let name = file.path().file_name().map_or_else(
                || "the dropped file".to_owned(),
                |n| n.to_string_lossy().into_owned(),
            );
            self.read(ctx, name, file);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[allow(
        clippy::needless_pass_by_value,
        reason = "the same signature as the wasm version, which moves the handle into a future"
    )]
    fn read(&self, _ctx: &egui::Context, name: String, file: egui::DroppedFileHandle) {
        let bytes = bounded(file.bytes());
        self.push((name, bytes));
    }

    #[cfg(target_arch = "wasm32")]
    fn read(&self, ctx: &egui::Context, name: String, file: egui::DroppedFileHandle) {
        let inbox = self.clone();
        let ctx = ctx.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let bytes = bounded(file.bytes_async().await);
            inbox.push((name, bytes));
            ctx.request_repaint();
        });
    }

    /// Adds a read file (also how tests deliver one).
    pub fn push(&self, file: ReadFile) {
        if let Ok(mut q) = self.0.lock() {
            q.push(file);
        }
    }

    /// The oldest file read and not yet taken.
    pub fn take(&self) -> Option<ReadFile> {
        let mut q = self.0.lock().ok()?;
        (!q.is_empty()).then(|| q.remove(0))
    }
}

fn bounded(bytes: Result<Vec<u8>, String>) -> Result<Vec<u8>, String> {
    let bytes = bytes?;
    if bytes.len() > MAX_FILE_BYTES {
        Err(format!(
            "the file has {} bytes; the limit is {MAX_FILE_BYTES} (5 MB)",
            bytes.len()
        ))
    } else {
        Ok(bytes)
    }
}
