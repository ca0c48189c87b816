//! Little-endian encoding of FMU states: pointer-free, the same on every platform.

/// Appends values to a byte buffer.
pub struct Writer<'a>(pub &'a mut Vec<u8>);

impl Writer<'_> {
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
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
    pub fn bool(&mut self, v: bool) {
        self.u8(u8::from(v));
    }
    /// A length-prefixed byte string.
    pub fn bytes(&mut self, v: &[u8]) {
        self.u32(u32::try_from(v.len()).expect("FMU state parts are far below 4 GiB"));
        self.0.extend_from_slice(v);
    }
}

/// Bytes that end before the value being read, or hold an impossible value.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ReadError {
    #[error("truncated: {needed} bytes needed at offset {offset} of {length}")]
    Truncated { offset: usize, needed: usize, length: usize },
    #[error("invalid {what} at offset {offset}")]
    Invalid { offset: usize, what: &'static str },
}

/// Reads values from a byte string in the order a [`Writer`] wrote them.
pub struct Reader<'a> {
    bytes: &'a [u8],
    offset: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, offset: 0 }
    }

    pub fn take(&mut self, n: usize) -> Result<&'a [u8], ReadError> {
        let end = self.offset.checked_add(n).filter(|&end| end <= self.bytes.len());
        let end = end.ok_or(ReadError::Truncated { offset: self.offset, needed: n, length: self.bytes.len() })?;
        let taken = &self.bytes[self.offset..end];
        self.offset = end;
        Ok(taken)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], ReadError> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }

    pub fn u8(&mut self) -> Result<u8, ReadError> {
        Ok(self.array::<1>()?[0])
    }
    pub fn u32(&mut self) -> Result<u32, ReadError> {
        self.array().map(u32::from_le_bytes)
    }
    pub fn u64(&mut self) -> Result<u64, ReadError> {
        self.array().map(u64::from_le_bytes)
    }
    pub fn f64(&mut self) -> Result<f64, ReadError> {
        self.array().map(f64::from_le_bytes)
    }
    pub fn bool(&mut self) -> Result<bool, ReadError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(self.invalid_before(1, "boolean")),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], ReadError> {
        let n = self.u32()? as usize;
        self.take(n)
    }

    /// An error for the value of `size` bytes just read.
    pub fn invalid_before(&self, size: usize, what: &'static str) -> ReadError {
        ReadError::Invalid { offset: self.offset - size, what }
    }

    /// Fails unless every byte was read.
    pub fn finish(self) -> Result<(), ReadError> {
        if self.offset == self.bytes.len() {
            Ok(())
        } else {
            Err(ReadError::Invalid { offset: self.offset, what: "trailing bytes" })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_back_what_was_written() {
        let mut buf = Vec::new();
        let mut w = Writer(&mut buf);
        w.u8(7);
        w.u32(0xdead_beef);
        w.u64(u64::MAX - 1);
        w.f64(-0.0);
        w.bool(true);
        w.bytes(b"abc");
        let mut r = Reader::new(&buf);
        assert_eq!(r.u8(), Ok(7));
        assert_eq!(r.u32(), Ok(0xdead_beef));
        assert_eq!(r.u64(), Ok(u64::MAX - 1));
        assert_eq!(r.f64().map(f64::to_bits), Ok((-0.0f64).to_bits()));
        assert_eq!(r.bool(), Ok(true));
        assert_eq!(r.bytes(), Ok(&b"abc"[..]));
        assert_eq!(r.finish(), Ok(()));
    }

    #[test]
    fn rejects_short_and_impossible_bytes() {
        assert_eq!(Reader::new(&[1, 2]).u32(), Err(ReadError::Truncated { offset: 0, needed: 4, length: 2 }));
        assert_eq!(Reader::new(&[2]).bool(), Err(ReadError::Invalid { offset: 0, what: "boolean" }));
        // A length prefix far beyond the end.
        assert!(matches!(Reader::new(&[255, 255, 255, 255]).bytes(), Err(ReadError::Truncated { .. })));
        assert!(Reader::new(&[0]).finish().is_err());
    }
}
