// `srgb`: no gamma in the shader: the host draws into an sRGB attachment, which encodes the
// linear colour on store.
#define ENCODE_GAMMA(c) (c)
