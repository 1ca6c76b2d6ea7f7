//! A neighbour-list entry: the partner's index in the low 27 bits, the periodic image
//! code of the pair in the high 5 bits.

/// Bits of a list entry below the image code.
pub const IMAGE_SHIFT: u32 = 27;

/// Partner index of a list entry.
#[inline(always)]
pub fn partner(entry: u32) -> usize {
    (entry & ((1 << IMAGE_SHIFT) - 1)) as usize
}

/// Image code of a list entry (see [`super::Domain::minimum_image_code`]).
#[inline(always)]
pub fn image(entry: u32) -> usize {
    (entry >> IMAGE_SHIFT) as usize
}
