//! The byte encoding of a solver checkpoint: little-endian scalars, and arrays as a `u64` length
//! followed by their elements. The reader checks every array's length against the solver's own
//! count before allocating, so no byte string makes it allocate more than the solver holds.

use super::CheckpointError;
use sph_kernels::{Real, Vector};

/// Appends values to a checkpoint.
pub(super) struct Writer<'a>(pub &'a mut Vec<u8>);

impl Writer<'_> {
    pub fn bytes(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
    }
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
    }
    /// Scalars of either precision, each as the `f64` it converts to exactly (so a checkpoint
    /// reads the same in both, and a single-precision value comes back with its bits).
    pub fn reals<R: Real>(&mut self, v: &[R]) {
        self.u64(v.len() as u64);
        for &x in v {
            self.f64(x.to_f64());
        }
    }
    pub fn vectors<V: Vector>(&mut self, v: &[V]) {
        self.u64(v.len() as u64);
        for x in v {
            for d in 0..V::DIM {
                self.f64(x.get(d).to_f64());
            }
        }
    }
    pub fn u32s(&mut self, v: &[u32]) {
        self.u64(v.len() as u64);
        for &x in v {
            self.u32(x);
        }
    }
    pub fn flags(&mut self, v: &[bool]) {
        self.u64(v.len() as u64);
        self.0.extend(v.iter().map(|&b| b as u8));
    }
}

/// Reads values back, failing with [`CheckpointError::Corrupt`] where the bytes run out.
pub(super) struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

type Read<T> = Result<T, CheckpointError>;

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, at: 0 }
    }

    /// True when every byte was read.
    pub fn at_end(&self) -> bool {
        self.at == self.bytes.len()
    }

    pub fn take(&mut self, n: usize) -> Read<&'a [u8]> {
        let end = self
            .at
            .checked_add(n)
            .ok_or(CheckpointError::Corrupt("length overflow"))?;
        let s = self
            .bytes
            .get(self.at..end)
            .ok_or(CheckpointError::Corrupt("cut short"))?;
        self.at = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Read<[u8; N]> {
        let mut b = [0; N];
        b.copy_from_slice(self.take(N)?);
        Ok(b)
    }
    pub fn u32(&mut self) -> Read<u32> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Read<u64> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Read<f64> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    /// An array length, which must be `expected` (the solver's own count of `what`).
    fn len(&mut self, expected: usize, what: &'static str) -> Read<usize> {
        let n = self.u64()?;
        if n != expected as u64 {
            return Err(CheckpointError::Mismatch {
                what,
                found: n.to_string(),
                expected: expected.to_string(),
            });
        }
        Ok(expected)
    }
    pub fn str(&mut self) -> Read<String> {
        let n = usize::try_from(self.u64()?).map_err(|_| CheckpointError::Corrupt("length overflow"))?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| CheckpointError::Corrupt("text"))
    }
    pub fn reals<R: Real>(&mut self, n: usize, what: &'static str) -> Read<Vec<R>> {
        let n = self.len(n, what)?;
        (0..n).map(|_| Ok(R::from_f64(self.f64()?))).collect()
    }
    pub fn vectors<V: Vector>(&mut self, n: usize, what: &'static str) -> Read<Vec<V>> {
        let n = self.len(n, what)?;
        (0..n)
            .map(|_| {
                let mut c = [0.0; 3];
                for item in c.iter_mut().take(V::DIM) {
                    *item = self.f64()?;
                }
                Ok(V::from_f64_slice(&c))
            })
            .collect()
    }
    pub fn u32s(&mut self, n: usize, what: &'static str) -> Read<Vec<u32>> {
        let n = self.len(n, what)?;
        (0..n).map(|_| self.u32()).collect()
    }
    pub fn flags(&mut self, n: usize, what: &'static str) -> Read<Vec<bool>> {
        let n = self.len(n, what)?;
        (0..n)
            .map(|_| match self.take(1)?[0] {
                0 => Ok(false),
                1 => Ok(true),
                _ => Err(CheckpointError::Corrupt("flag")),
            })
            .collect()
    }
}
