//! The PNG importer never panics on structurally plausible PNGs either (issue 10). Unlike
//! `fuzz_png.rs` (random bytes and flips, which the decoder mostly rejects at the first CRC),
//! these mutations keep every chunk's CRC correct, so the decoder gets past the chunk layer
//! into the header checks, the inflate stream, the scanline filters and the colour
//! conversions: IHDR fields set to any value (width, height, bit depth, colour type,
//! interlace), chunk data edited, chunks dropped, duplicated or reordered, images of every
//! colour type and bit depth. Each gives `Ok` (a mask with both solid and pore) or a typed
//! error naming the source.
//!
//! 256 cases per property, or `PROPTEST_CASES=<n>` for a longer campaign:
//! `PROPTEST_CASES=20000 cargo test --release -p pfsph-geometry --test fuzz_png_chunks`.

use image::{DynamicImage, ImageFormat};
use pfsph_geometry::{GeometryError, PixelMask, SolidColour, mask_from_png_bytes};
use proptest::prelude::*;

fn config() -> ProptestConfig {
    ProptestConfig::with_cases(
        std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(256),
    )
}

/// A valid PNG of `w × h` pixels in one of six colour types / bit depths.
fn valid_png(kind: u8, w: u32, h: u32, seed: u8) -> Vec<u8> {
    let gray =
        image::GrayImage::from_fn(w, h, |x, y| image::Luma([((x * 37 + y * 11) as u8) ^ seed]));
    let img = match kind % 6 {
        0 => DynamicImage::ImageLuma8(gray),
        1 => DynamicImage::ImageLumaA8(DynamicImage::ImageLuma8(gray).to_luma_alpha8()),
        2 => DynamicImage::ImageRgb8(DynamicImage::ImageLuma8(gray).to_rgb8()),
        3 => DynamicImage::ImageRgba8(DynamicImage::ImageLuma8(gray).to_rgba8()),
        4 => DynamicImage::ImageLuma16(DynamicImage::ImageLuma8(gray).to_luma16()),
        _ => DynamicImage::ImageRgb16(DynamicImage::ImageLuma8(gray).to_rgb16()),
    };
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), ImageFormat::Png)
        .unwrap();
    out
}

/// (type, data) of each chunk after the 8-byte signature.
fn chunks(png: &[u8]) -> Vec<([u8; 4], Vec<u8>)> {
    let mut v = Vec::new();
    let mut at = 8;
    while at + 12 <= png.len() {
        let len = u32::from_be_bytes(png[at..at + 4].try_into().unwrap()) as usize;
        let kind: [u8; 4] = png[at + 4..at + 8].try_into().unwrap();
        v.push((kind, png[at + 8..at + 8 + len].to_vec()));
        at += 12 + len;
    }
    v
}

/// A PNG from chunks, with correct lengths and CRCs.
fn assemble(chunks: &[([u8; 4], Vec<u8>)]) -> Vec<u8> {
    let mut png = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    for (kind, data) in chunks {
        png.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        png.extend_from_slice(&body);
        png.extend_from_slice(&crc32(&body).to_be_bytes());
    }
    png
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

fn check(r: Result<PixelMask, GeometryError>) -> Result<(), TestCaseError> {
    match r {
        Ok(m) => prop_assert!(m.solid_count() > 0 && m.pore_count() > 0),
        Err(e @ GeometryError::ImageDecode { .. }) => {
            prop_assert!(e.to_string().starts_with("fuzz.png "), "{e}");
        }
        Err(GeometryError::ImageAllPore { .. } | GeometryError::ImageAllSolid { .. }) => {}
        Err(e) => prop_assert!(false, "unexpected error kind: {e}"),
    }
    Ok(())
}

#[derive(Debug, Clone)]
enum Mutation {
    /// Overwrite IHDR byte `k` (0..13: width, height, depth, colour, compression, filter,
    /// interlace) with `v`.
    Header(usize, u8),
    /// Set the width and height.
    Size(u32, u32),
    /// Overwrite a byte of a chunk's data.
    Data(usize, usize, u8),
    /// Cut a chunk's data to a length.
    Cut(usize, usize),
    /// Remove a chunk.
    Drop(usize),
    /// Duplicate a chunk.
    Duplicate(usize),
    /// Swap two chunks.
    Swap(usize, usize),
    /// Insert a chunk of a given type and data.
    Insert(usize, [u8; 4], Vec<u8>),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let kinds = prop::sample::select(vec![
        *b"IHDR", *b"PLTE", *b"IDAT", *b"IEND", *b"tRNS", *b"gAMA", *b"zzZz",
    ]);
    prop_oneof![
        3 => (0usize..13, any::<u8>()).prop_map(|(k, v)| Mutation::Header(k, v)),
        1 => (prop_oneof![0u32..70, Just(u32::MAX), Just(1 << 31), Just(70_000)],
              prop_oneof![0u32..70, Just(u32::MAX), Just(1 << 31), Just(70_000)])
            .prop_map(|(w, h)| Mutation::Size(w, h)),
        3 => (any::<usize>(), any::<usize>(), any::<u8>()).prop_map(|(c, k, v)| Mutation::Data(c, k, v)),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(c, n)| Mutation::Cut(c, n)),
        1 => any::<usize>().prop_map(Mutation::Drop),
        1 => any::<usize>().prop_map(Mutation::Duplicate),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
        1 => (any::<usize>(), kinds, prop::collection::vec(any::<u8>(), 0..64))
            .prop_map(|(a, k, d)| Mutation::Insert(a, k, d)),
    ]
}

fn mutate(c: &mut Vec<([u8; 4], Vec<u8>)>, m: &Mutation) {
    let n = c.len();
    match m {
        Mutation::Header(k, v) => {
            if let Some((_, d)) = c.iter_mut().find(|(t, _)| t == b"IHDR")
                && *k < d.len()
            {
                d[*k] = *v;
            }
        }
        Mutation::Size(w, h) => {
            if let Some((_, d)) = c.iter_mut().find(|(t, _)| t == b"IHDR")
                && d.len() >= 8
            {
                d[..4].copy_from_slice(&w.to_be_bytes());
                d[4..8].copy_from_slice(&h.to_be_bytes());
            }
        }
        Mutation::Data(i, k, v) => {
            if n > 0 {
                let d = &mut c[i % n].1;
                if !d.is_empty() {
                    let at = k % d.len();
                    d[at] = *v;
                }
            }
        }
        Mutation::Cut(i, len) => {
            if n > 0 {
                let d = &mut c[i % n].1;
                let keep = len % (d.len() + 1);
                d.truncate(keep);
            }
        }
        Mutation::Drop(i) => {
            if n > 0 {
                c.remove(i % n);
            }
        }
        Mutation::Duplicate(i) => {
            if n > 0 {
                let x = c[i % n].clone();
                c.insert(i % n, x);
            }
        }
        Mutation::Swap(a, b) => {
            if n > 0 {
                c.swap(a % n, b % n);
            }
        }
        Mutation::Insert(a, k, d) => c.insert(a % (n + 1), (*k, d.clone())),
    }
}

#[test]
fn the_unmutated_images_import() {
    // The mutations start from images the importer reads: every colour type gives a mask.
    for kind in 0..6 {
        let png = valid_png(kind, 17, 9, 3);
        assert_eq!(
            assemble(&chunks(&png)),
            png,
            "chunk round trip, kind {kind}"
        );
        let m = mask_from_png_bytes(&png, "fuzz.png", 1e-5, SolidColour::Black).unwrap();
        assert_eq!((m.solid_count() + m.pore_count()), 17 * 9);
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn pngs_with_valid_crcs_and_mutated_chunks_never_panic(
        kind in any::<u8>(),
        w in 1u32..48,
        h in 1u32..48,
        seed in any::<u8>(),
        mutations in prop::collection::vec(mutation(), 1..5),
        white in any::<bool>(),
    ) {
        let mut c = chunks(&valid_png(kind, w, h, seed));
        for m in &mutations {
            mutate(&mut c, m);
        }
        let colour = if white { SolidColour::White } else { SolidColour::Black };
        check(mask_from_png_bytes(&assemble(&c), "fuzz.png", 1e-5, colour))?;
    }

    #[test]
    fn random_idat_streams_never_panic(
        w in 1u32..64,
        h in 1u32..64,
        depth_colour in prop::sample::select(vec![(1u8, 0u8), (2, 0), (4, 0), (8, 0), (16, 0), (8, 2), (16, 2), (1, 3), (8, 3), (8, 4), (8, 6), (16, 6)]),
        interlace in 0u8..2,
        zlib in prop::collection::vec(any::<u8>(), 0..512),
        deflated in any::<bool>(),
    ) {
        // A correct header and an IDAT that is random, or random scanlines deflated correctly.
        let mut ihdr = Vec::new();
        ihdr.extend_from_slice(&w.to_be_bytes());
        ihdr.extend_from_slice(&h.to_be_bytes());
        ihdr.extend_from_slice(&[depth_colour.0, depth_colour.1, 0, 0, interlace]);
        let idat = if deflated {
            // A stored (uncompressed) zlib stream of the random bytes, with a correct Adler-32.
            let mut s = vec![0x78, 0x01];
            for (k, block) in zlib.chunks(65535).enumerate() {
                let last = (k + 1) * 65535 >= zlib.len();
                s.push(u8::from(last));
                s.extend_from_slice(&(block.len() as u16).to_le_bytes());
                s.extend_from_slice(&(!(block.len() as u16)).to_le_bytes());
                s.extend_from_slice(block);
            }
            if zlib.is_empty() {
                s.extend_from_slice(&[1, 0, 0, 0xff, 0xff]);
            }
            let (mut a, mut b) = (1u32, 0u32);
            for &x in &zlib {
                a = (a + x as u32) % 65521;
                b = (b + a) % 65521;
            }
            s.extend_from_slice(&((b << 16) | a).to_be_bytes());
            s
        } else {
            zlib
        };
        let mut c = vec![(*b"IHDR", ihdr)];
        if depth_colour.1 == 3 {
            c.push((*b"PLTE", (0..=255u8).flat_map(|v| [v, v, v]).collect()));
        }
        c.push((*b"IDAT", idat));
        c.push((*b"IEND", Vec::new()));
        check(mask_from_png_bytes(&assemble(&c), "fuzz.png", 1e-5, SolidColour::Black))?;
    }
}

#[test]
fn chunk_mutations_reach_past_the_chunk_layer() {
    // A fixed-seed sample of the mutations above must give both readable masks and a variety
    // of decoder errors (header, inflate, filter, size...), not one CRC error over and over.
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = (
        any::<u8>(),
        1u32..48,
        1u32..48,
        prop::collection::vec(mutation(), 1..3),
    );
    let mut ok = 0;
    let mut reasons = std::collections::BTreeSet::new();
    for _ in 0..400 {
        let (kind, w, h, mutations) = strategy.new_tree(&mut runner).unwrap().current();
        let mut c = chunks(&valid_png(kind, w, h, 5));
        for m in &mutations {
            mutate(&mut c, m);
        }
        match mask_from_png_bytes(&assemble(&c), "fuzz.png", 1e-5, SolidColour::Black) {
            Ok(_) => ok += 1,
            Err(GeometryError::ImageDecode { reason, .. }) => {
                // The kind of error, without the numbers in it.
                reasons.insert(
                    reason
                        .chars()
                        .filter(|c| !c.is_ascii_digit())
                        .collect::<String>(),
                );
            }
            Err(_) => {}
        }
    }
    assert!(ok >= 40, "only {ok} of 400 mutated images decoded");
    assert!(
        reasons.len() >= 8,
        "too few kinds of decoder error: {reasons:#?}"
    );
}
