// Godot 4 resource packs (PCK format 3, Godot 4.4+): a reader and a writer, so tests can run
// scenes of their own in the engine of a web export. All numbers little-endian:
//   header    "GDPC", u32 format 3, u32 major, minor, patch, u32 flags (2: file offsets count
//             from the file base), u64 file base, u64 directory offset (from the pack's start),
//             16 reserved u32 — 104 bytes, padded to 16 (the file base, 112)
//   files     back to back from the file base, each padded to 16 bytes
//   directory u32 count, then per file: u32 path length (the path NUL-padded to a multiple of 4),
//             the path without "res://", u64 offset (from the file base), u64 size, the content's
//             16-byte MD5, u32 flags 0
import { createHash } from 'node:crypto';

const MAGIC = 0x43504447; // "GDPC"
const HEADER_BYTES = 104;
const RELATIVE_TO_FILE_BASE = 2;
const ENCRYPTED_DIRECTORY = 1;

const padding = (n: number, to: number): number => (to - (n % to)) % to;

export interface PackEntry {
  /** The path without "res://". */
  path: string;
  data: Buffer;
  /** The MD5 the directory records (hex), and whether the data matches it. */
  md5: string;
  md5Matches: boolean;
}

export interface Pack {
  version: { major: number; minor: number; patch: number };
  entries: PackEntry[];
}

/** Paths are stored without "res://"; either spelling is accepted. */
export function packPath(path: string): string {
  return path.startsWith('res://') ? path.slice('res://'.length) : path.replace(/^\/+/, '');
}

export function readPack(bytes: Uint8Array): Pack {
  const buffer = Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (buffer.length < HEADER_BYTES || buffer.readUInt32LE(0) !== MAGIC) throw new Error('readPack: not a Godot pack (no GDPC magic)');
  const format = buffer.readUInt32LE(4);
  if (format !== 3) throw new Error(`readPack: pack format ${format}; only format 3 (Godot 4.4+) is read`);
  const flags = buffer.readUInt32LE(20);
  if (flags & ENCRYPTED_DIRECTORY) throw new Error('readPack: the directory is encrypted');
  const base = flags & RELATIVE_TO_FILE_BASE ? Number(buffer.readBigUInt64LE(24)) : 0;
  let at = Number(buffer.readBigUInt64LE(32));
  const count = buffer.readUInt32LE(at);
  at += 4;
  const entries: PackEntry[] = [];
  for (let i = 0; i < count; i++) {
    const length = buffer.readUInt32LE(at);
    const path = buffer.toString('utf8', at + 4, at + 4 + length).replace(/\0+$/, '');
    at += 4 + length;
    const offset = base + Number(buffer.readBigUInt64LE(at));
    const size = Number(buffer.readBigUInt64LE(at + 8));
    const md5 = buffer.subarray(at + 16, at + 32);
    at += 36;
    const data = buffer.subarray(offset, offset + size);
    entries.push({ path, data, md5: md5.toString('hex'), md5Matches: createHash('md5').update(data).digest().equals(md5) });
  }
  return { version: { major: buffer.readUInt32LE(8), minor: buffer.readUInt32LE(12), patch: buffer.readUInt32LE(16) }, entries };
}

export interface PackFile {
  /** With or without "res://". */
  path: string;
  /** Text is written as UTF-8. */
  data: Uint8Array | string;
}

/** A pack of these files (a later file of the same path replaces an earlier one), for Godot 4.6 by default. */
export function writePack(files: readonly PackFile[], version = { major: 4, minor: 6, patch: 0 }): Buffer {
  const byPath = new Map<string, Buffer>();
  for (const { path, data } of files) {
    if (typeof path !== 'string' || packPath(path) === '') throw new TypeError(`writePack: every file needs a path (got '${String(path)}')`);
    byPath.set(packPath(path), typeof data === 'string' ? Buffer.from(data, 'utf8') : Buffer.from(data));
  }
  const fileBase = HEADER_BYTES + padding(HEADER_BYTES, 16);
  const parts: Buffer[] = [];
  const directory: Buffer[] = [Buffer.alloc(4)];
  directory[0]!.writeUInt32LE(byPath.size, 0);
  let offset = 0;
  for (const [path, data] of byPath) {
    const name = Buffer.from(path, 'utf8');
    const nameLength = name.length + padding(name.length, 4);
    const record = Buffer.alloc(4 + nameLength + 36);
    record.writeUInt32LE(nameLength, 0);
    name.copy(record, 4);
    record.writeBigUInt64LE(BigInt(offset), 4 + nameLength);
    record.writeBigUInt64LE(BigInt(data.length), 12 + nameLength);
    createHash('md5').update(data).digest().copy(record, 20 + nameLength);
    directory.push(record);
    parts.push(data, Buffer.alloc(padding(data.length, 16)));
    offset += data.length + padding(data.length, 16);
  }
  const header = Buffer.alloc(fileBase);
  header.writeUInt32LE(MAGIC, 0);
  header.writeUInt32LE(3, 4);
  header.writeUInt32LE(version.major, 8);
  header.writeUInt32LE(version.minor, 12);
  header.writeUInt32LE(version.patch, 16);
  header.writeUInt32LE(RELATIVE_TO_FILE_BASE, 20);
  header.writeBigUInt64LE(BigInt(fileBase), 24);
  header.writeBigUInt64LE(BigInt(fileBase + offset), 32);
  return Buffer.concat([header, ...parts, ...directory]);
}
