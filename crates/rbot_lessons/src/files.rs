//! Files a student drops on the window or picks with the browser's file dialog (a URDF file, a grid
//! map): read natively at once, and on the web asynchronously (browsers only read files that way),
//! then handed to the lesson on a later frame. Reads are bounded to [`MAX_FILE_BYTES`]; anything
//! larger is an error, not a hang.
//!
//! Each egui context has one inbox ([`FileInbox::global`]): the host (the web app) puts picked files
//! in it, [`FileInbox::collect_dropped`] puts dropped ones, and the lesson on screen takes them. The
//! file dialog belongs to the host: a lesson asks for it with [`request_pick`], which works only when
//! the host installed a handler ([`set_pick_handler`]; the web app does, the native app and tests do
//! not — there a file is dropped or its text pasted).

use std::sync::{Arc, Mutex};

/// The largest file a lesson reads, bytes (5 MB, the same bound as [`rbot_core::urdf::MAX_URDF_BYTES`]).
pub const MAX_FILE_BYTES: usize = rbot_core::urdf::MAX_URDF_BYTES;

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

/// Opens a file dialog accepting the given types (e.g. `".urdf,.xml"`) and delivers the chosen file
/// to [`FileInbox::global`].
pub type PickHandler = Arc<dyn Fn(&'static str) + Send + Sync>;

fn inbox_id() -> egui::Id {
    egui::Id::unique("rbot_file_inbox")
}

fn handler_id() -> egui::Id {
    egui::Id::unique("rbot_pick_handler")
}

/// Installs the host's file dialog for `ctx`.
pub fn set_pick_handler(ctx: &egui::Context, handler: PickHandler) {
    ctx.data_mut(|d| d.insert_temp(handler_id(), handler));
}

/// Whether the host can open a file dialog.
pub fn picker_available(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<PickHandler>(handler_id()).is_some())
}

/// Asks the host to open its file dialog for `accept` (e.g. `".urdf,.xml"`); `false` if it has none.
pub fn request_pick(ctx: &egui::Context, accept: &'static str) -> bool {
    match ctx.data(|d| d.get_temp::<PickHandler>(handler_id())) {
        Some(handler) => {
            handler(accept);
            true
        }
        None => false,
    }
}

impl FileInbox {
    /// The inbox of `ctx`, shared by the host and every lesson shown in it.
    pub fn global(ctx: &egui::Context) -> Self {
        ctx.data_mut(|d| d.get_temp_mut_or_default::<Self>(inbox_id()).clone())
    }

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

    /// Adds a read file (also how tests deliver one); more than [`MAX_FILE_BYTES`] becomes an error.
    pub fn push(&self, file: ReadFile) {
        let (name, bytes) = file;
        if let Ok(mut q) = self.0.lock() {
            q.push((name, bounded(bytes)));
        }
    }

    /// The oldest file read and not yet taken.
    pub fn take(&self) -> Option<ReadFile> {
        let mut q = self.0.lock().ok()?;
        (!q.is_empty()).then(|| q.remove(0))
    }
}

/// `bytes`, or an error when there are more than [`MAX_FILE_BYTES`] of them.
///
/// # Errors
/// The read error, or the size over the limit.
pub fn bounded(bytes: Result<Vec<u8>, String>) -> Result<Vec<u8>, String> {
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
