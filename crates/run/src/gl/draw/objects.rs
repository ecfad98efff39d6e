//! The GL objects one draw makes, recorded as they are made and deleted together when the
//! draw ends, on success and on every error path alike.

use glow::HasContext;

/// The GL objects of one draw, deleted on drop.
pub(super) struct Objects<'g> {
    gl: &'g glow::Context,
    pub shaders: Vec<glow::Shader>,
    pub programs: Vec<glow::Program>,
    pub buffers: Vec<glow::Buffer>,
    pub renderbuffers: Vec<glow::Renderbuffer>,
    pub framebuffers: Vec<glow::Framebuffer>,
    pub queries: Vec<glow::Query>,
    pub textures: Vec<glow::Texture>,
}

impl<'g> Objects<'g> {
    pub fn new(gl: &'g glow::Context) -> Self {
        Objects {
            gl,
            shaders: Vec::new(),
            programs: Vec::new(),
            buffers: Vec::new(),
            renderbuffers: Vec::new(),
            framebuffers: Vec::new(),
            queries: Vec::new(),
            textures: Vec::new(),
        }
    }
}

impl Drop for Objects<'_> {
    fn drop(&mut self) {
        // SAFETY: every object was made by this draw on this context, which is current (the
        // draw's invariant) and finished with them (`glFinish` or an error came first); each
        // is deleted once. Deleting takes names, not memory: a name GL did not know would be
        // a GL error, nothing worse.
        unsafe {
            self.gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            self.shaders.iter().for_each(|o| self.gl.delete_shader(*o));
            self.programs
                .iter()
                .for_each(|o| self.gl.delete_program(*o));
            self.buffers.iter().for_each(|o| self.gl.delete_buffer(*o));
            self.renderbuffers
                .iter()
                .for_each(|o| self.gl.delete_renderbuffer(*o));
            self.framebuffers
                .iter()
                .for_each(|o| self.gl.delete_framebuffer(*o));
            self.queries.iter().for_each(|o| self.gl.delete_query(*o));
            self.textures
                .iter()
                .for_each(|o| self.gl.delete_texture(*o));
        }
    }
}
