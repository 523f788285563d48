//! The PNG importer never panics: arbitrary bytes, and valid PNGs with random corruption,
//! always give `Ok` or a typed error.

use pfsph_geometry::{GeometryError, SolidColour, mask_from_png_bytes};
use proptest::prelude::*;

fn valid_png(w: u32, h: u32, seed: u8) -> Vec<u8> {
    let pixels: Vec<u8> = (0..w * h)
        .map(|k| (k as u8).wrapping_mul(37) ^ seed)
        .collect();
    let img = image::GrayImage::from_raw(w, h, pixels).unwrap();
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

fn check(r: Result<pfsph_geometry::PixelMask, GeometryError>) {
    match r {
        Ok(m) => {
            assert!(m.solid_count() > 0 && m.pore_count() > 0);
        }
        Err(
            GeometryError::ImageDecode { .. }
            | GeometryError::ImageAllPore { .. }
            | GeometryError::ImageAllSolid { .. }
            | GeometryError::InvalidPixelSize { .. },
        ) => {}
        Err(e) => panic!("unexpected error kind: {e}"),
    }
}

proptest! {
    // 512 cases per property, or `PROPTEST_CASES` (a longer campaign on demand).
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(512)
    ))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..2048), px in any::<f64>()) {
        check(mask_from_png_bytes(&bytes, "fuzz.png", px, SolidColour::Black));
    }

    #[test]
    fn png_signature_then_garbage_never_panics(tail in proptest::collection::vec(any::<u8>(), 0..1024)) {
        let mut bytes = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
        bytes.extend(tail);
        check(mask_from_png_bytes(&bytes, "fuzz.png", 1e-5, SolidColour::White));
    }

    #[test]
    fn corrupted_png_never_panics(
        w in 1u32..40,
        h in 1u32..40,
        seed in any::<u8>(),
        flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..16),
        cut in any::<usize>(),
    ) {
        let mut bytes = valid_png(w, h, seed);
        for (pos, val) in flips {
            let n = bytes.len();
            bytes[pos % n] = val;
        }
        let n = bytes.len();
        bytes.truncate(1 + cut % n);
        check(mask_from_png_bytes(&bytes, "fuzz.png", 1e-5, SolidColour::Black));
    }
}

#[test]
fn huge_declared_dimensions_are_refused_not_allocated() {
    // A valid IHDR declaring 60000 × 60000 pixels with no image data.
    let mut png = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(b"IHDR");
    ihdr.extend_from_slice(&60000u32.to_be_bytes());
    ihdr.extend_from_slice(&60000u32.to_be_bytes());
    ihdr.extend_from_slice(&[8, 0, 0, 0, 0]);
    png.extend_from_slice(&13u32.to_be_bytes());
    png.extend_from_slice(&ihdr);
    png.extend_from_slice(&crc32(&ihdr).to_be_bytes());
    for (kind, data) in [(&b"IDAT"[..], &[0x78u8, 0x9c][..]), (&b"IEND"[..], &[][..])] {
        let mut chunk = kind.to_vec();
        chunk.extend_from_slice(data);
        png.extend_from_slice(&(data.len() as u32).to_be_bytes());
        png.extend_from_slice(&chunk);
        png.extend_from_slice(&crc32(&chunk).to_be_bytes());
    }
    let e = mask_from_png_bytes(&png, "huge.png", 1e-5, SolidColour::Black).unwrap_err();
    assert_eq!(
        e.to_string(),
        "huge.png is not a readable PNG image: image of 60000×60000 pixels exceeds the limit of 268435456 pixels"
    );
}

fn crc32(data: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}
