//! A headless GL context: Mesa's EGL on its surfaceless platform, no window, no X, no
//! config (`EGL_KHR_no_config_context`); the caller draws into framebuffer objects.
//!
//! libEGL is loaded at run time (as ash loads the Vulkan loader), so a machine without it
//! fails here with the Debian packages to install, never at link time and never silently.

use khronos_egl as egl;

use crate::Error;

/// `EGL_PLATFORM_SURFACELESS_MESA` (EGL_MESA_platform_surfaceless).
const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;

/// The Debian packages the GL runner needs: the EGL and GLES dispatch libraries (glvnd),
/// Mesa's EGL vendor library, and Mesa's DRI drivers, which hold llvmpipe for GL.
pub const PACKAGES: &str = "libegl1 libegl-mesa0 libgles2 libgl1-mesa-dri";

/// Which GL a context speaks. The source's dialect decides: ESSL 1.00 is GLES 2's language,
/// ESSL 3.00/3.10 GLES 3's, and desktop GLSL 1.10/1.20 only a desktop (compatibility)
/// context compiles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Api {
    /// OpenGL ES 2.0: ESSL 1.00 only.
    Gles2,
    /// OpenGL ES 3.x, for ESSL 3.00 sources.
    Gles3,
    /// Desktop OpenGL, compatibility profile.
    Gl,
}

impl Api {
    /// The context a GLSL source needs, from its `#version` (none: GLSL 1.10 by the GLSL
    /// spec; the canonical shaders are written to be ESSL 1.00 too, and GLES 2 is what
    /// WebGL1 runs them on, so a source without `#version` is drawn as ESSL 1.00).
    pub fn for_source(text: &str) -> Api {
        match halfway::VersionDirective::find(text) {
            None => Api::Gles2,
            Some(v) if v.es && v.number == 100 => Api::Gles2,
            Some(v) if v.es => Api::Gles3,
            Some(_) => Api::Gl,
        }
    }

    /// The API's name in reports.
    pub fn name(self) -> &'static str {
        match self {
            Api::Gles2 => "OpenGL ES 2",
            Api::Gles3 => "OpenGL ES 3",
            Api::Gl => "OpenGL (compatibility)",
        }
    }
}

type Egl = egl::DynamicInstance<egl::EGL1_5>;

/// A current GL context on the calling thread. Not `Send`: EGL binds a context to the thread
/// that made it current.
pub struct GlContext {
    egl: Egl,
    display: egl::Display,
    context: egl::Context,
    /// The GL functions, loaded through EGL.
    pub gl: glow::Context,
    /// The API the context offers.
    pub api: Api,
    /// `GL_RENDERER`, e.g. `llvmpipe (LLVM 15.0.6, 256 bits)`.
    pub renderer: String,
    /// `GL_VERSION`, e.g. `OpenGL ES 3.2 Mesa 22.3.6`.
    pub version: String,
    _not_send: std::marker::PhantomData<*const ()>,
}

fn egl_error(call: &str, e: egl::Error) -> Error {
    Error::Gl(format!("{call} failed: {e}"))
}

fn require(extensions: &str, name: &str, which: &str) -> Result<(), Error> {
    if extensions.split_whitespace().any(|e| e == name) {
        Ok(())
    } else {
        Err(Error::NoGl(format!(
            "EGL has no {name} ({which} extensions: {extensions}); Mesa's EGL provides it: install {PACKAGES}"
        )))
    }
}

impl GlContext {
    /// Loads libEGL, opens the surfaceless display and makes a context of `api` current.
    pub fn new(api: Api) -> Result<GlContext, Error> {
        crate::quiet_loader();
        // SAFETY: libEGL.so.1 is the Khronos EGL ABI (glvnd's dispatcher); the instance keeps
        // the library loaded for as long as it lives.
        let egl = unsafe { Egl::load_required() }.map_err(|e| {
            Error::NoGl(format!(
                "cannot load EGL 1.5 (libEGL.so.1): {e}; install {PACKAGES} (apt-get install {PACKAGES})"
            ))
        })?;
        let client = egl
            .query_string(None, egl::EXTENSIONS)
            .map_err(|e| egl_error("eglQueryString", e))?
            .to_string_lossy()
            .into_owned();
        require(&client, "EGL_MESA_platform_surfaceless", "client")?;
        // SAFETY: the surfaceless platform takes no native display (EGL_DEFAULT_DISPLAY).
        let display = unsafe {
            egl.get_platform_display(
                PLATFORM_SURFACELESS_MESA,
                egl::DEFAULT_DISPLAY,
                &[egl::ATTRIB_NONE],
            )
        }
        .map_err(|e| egl_error("eglGetPlatformDisplay(surfaceless)", e))?;
        egl.initialize(display)
            .map_err(|e| egl_error("eglInitialize", e))?;
        let extensions = egl
            .query_string(Some(display), egl::EXTENSIONS)
            .map_err(|e| egl_error("eglQueryString", e))?
            .to_string_lossy()
            .into_owned();
        require(&extensions, "EGL_KHR_no_config_context", "display")?;
        require(&extensions, "EGL_KHR_surfaceless_context", "display")?;
        let (bind, attributes) = match api {
            Api::Gles2 => (
                egl::OPENGL_ES_API,
                vec![egl::CONTEXT_MAJOR_VERSION, 2, egl::NONE],
            ),
            Api::Gles3 => (
                egl::OPENGL_ES_API,
                vec![
                    egl::CONTEXT_MAJOR_VERSION,
                    3,
                    egl::CONTEXT_MINOR_VERSION,
                    1,
                    egl::NONE,
                ],
            ),
            Api::Gl => (
                egl::OPENGL_API,
                vec![
                    egl::CONTEXT_OPENGL_PROFILE_MASK,
                    egl::CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                    egl::NONE,
                ],
            ),
        };
        egl.bind_api(bind).map_err(|e| egl_error("eglBindAPI", e))?;
        // SAFETY: EGL_NO_CONFIG_KHR is the null config, which EGL_KHR_no_config_context
        // (checked above) allows.
        let no_config = unsafe { egl::Config::from_ptr(std::ptr::null_mut()) };
        let context = egl
            .create_context(display, no_config, None, &attributes)
            .map_err(|e| egl_error(&format!("eglCreateContext({})", api.name()), e))?;
        egl.make_current(display, None, None, Some(context))
            .map_err(|e| egl_error("eglMakeCurrent", e))?;
        // SAFETY: the context is current on this thread; EGL hands out core and extension
        // entry points alike (EGL 1.5).
        let gl = unsafe {
            glow::Context::from_loader_function(|name| {
                egl.get_proc_address(name)
                    .map_or(std::ptr::null(), |f| f as *const std::ffi::c_void)
            })
        };
        use glow::HasContext;
        // SAFETY: plain queries on the current context.
        let (renderer, version) = unsafe {
            (
                gl.get_parameter_string(glow::RENDERER),
                gl.get_parameter_string(glow::VERSION),
            )
        };
        Ok(GlContext {
            egl,
            display,
            context,
            gl,
            api,
            renderer,
            version,
            _not_send: std::marker::PhantomData,
        })
    }

    /// Makes this context the calling thread's current one, if it is not: GL calls go to
    /// whichever context is current, and a `GlContext` made later on the same thread (or
    /// dropped since) leaves another or none. Every draw calls this first, and again after
    /// anything it does not control (a [`Feed`](crate::feed::Feed)) has run, which is what lets
    /// its GL calls assume the objects they name are this context's.
    pub(crate) fn ensure_current(&self) -> Result<(), Error> {
        if self.egl.get_current_context() == Some(self.context) {
            return Ok(());
        }
        self.egl
            .make_current(self.display, None, None, Some(self.context))
            .map_err(|e| egl_error("eglMakeCurrent", e))
    }

    /// Whether the context offers a GL extension.
    pub fn has_extension(&self, name: &str) -> bool {
        use glow::HasContext;
        self.gl.supported_extensions().contains(name)
    }
}

impl Drop for GlContext {
    /// Releases and destroys the context. The display stays initialized: EGL hands every
    /// caller in the process the same surfaceless display, so terminating it here would pull
    /// it from under another thread's context.
    fn drop(&mut self) {
        let _ = self.egl.make_current(self.display, None, None, None);
        let _ = self.egl.destroy_context(self.display, self.context);
    }
}
