#!/bin/sh
# Seeds the fuzz targets' corpora (git-ignored), one folder per target:
#   fuzz/corpus/      npy_fuzz: small npy files and bare pickles written by numpy at run time, plus copies of
#                     the smallest VPR-Bench ground-truth files from shared/ when it is present;
#   fuzz/corpus-csv/  csv_ground_truth_fuzz: small ground_truth.csv files written here, plus copies of the
#                     smallest VPR-Bench ground_truth.csv files from shared/ when it is present.
# Usage: fuzz/make_corpus.sh [NPY_DIR [CSV_DIR]]. Nothing here is committed; rerun it to rebuild the folders.
set -e
here=$(cd "$(dirname "$0")" && pwd)
out="${1:-$here/corpus}"
csv_out="${2:-$here/corpus-csv}"
mkdir -p "$out" "$csv_out"

# CSV ground truth: each seed shows the reader one thing it accepts or refuses.
seed() { printf "$2" > "$csv_out/$1.csv"; }
seed plain 'query,refs\n0,0 1\n1,1\n2,-1\n3,\n'
seed crlf_bom '\357\273\277query,refs\r\n0,2 0 2\r\n1,"1 3"\r\n\r\n2,\t4\t5 \r\n'
seed out_of_range 'query,refs\n0,9\n1,-4 3\n2,+1 99999999999\n3,-1 -1\n'
seed repeated 'query,refs\n0,1\n1,2\n1,3\n'
seed skipped 'query,refs\n0,1\n2,2\n'
seed bad_fields 'query,refs\n0,1 x\nq,1\n0 1\n'
seed header_only 'query,refs\n'
seed no_header '0,1\n1,2\n'
/usr/bin/python3 - "$out" <<'PY'
import sys, pickle, numpy as np
out = sys.argv[1]
base = np.arange(6).reshape(2, 3)
numeric = {
    'f8': base.astype('<f8'), 'f4_be': base.astype('>f4'), 'u2': base.astype('<u2'), 'i1': base.astype('i1'),
    'b1': base % 2 == 0, 'fortran': np.asfortranarray(base.astype('<i4')), 'scalar': np.array(1.5),
    'empty': np.zeros((0, 2)), 'c16': np.array([1 + 2j]), 'S3': np.array([b'ab', b'c']), 'U2': np.array(['a', 'bc']),
}
for name, a in numeric.items():
    np.save('%s/num_%s.npy' % (out, name), a)
with open(out + '/num_v2.npy', 'wb') as f:
    np.lib.format.write_array(f, base.astype('<f8'), version=(2, 0))
with open(out + '/num_v3.npy', 'wb') as f:
    np.lib.format.write_array(f, base.astype('<f8'), version=(3, 0))
gt = np.empty((3, 2), dtype=object)
for i, refs in enumerate([[0, 1], [-1], (2,)]):
    gt[i, 0] = i
    gt[i, 1] = refs
items = np.empty(7, dtype=object)
items[:] = [np.arange(3), np.arange(3.0), np.float64(0.5), np.eye(2, dtype='>f4'), 1.33, 'h\u00e9', {'k': [b'\x00\xff']}]
for p in range(pickle.HIGHEST_PROTOCOL + 1):
    for name, a in (('gt', gt), ('items', items)):
        with open('%s/obj_%s_p%d.npy' % (out, name, p), 'wb') as f:
            np.lib.format.write_array_header_1_0(f, np.lib.format.header_data_from_array_1_0(a))
            pickle.dump(a, f, protocol=p)
        with open('%s/pkl_%s_p%d.pkl' % (out, name, p), 'wb') as f:
            pickle.dump(a, f, protocol=p)
PY
shared="${VPRBENCH_SHARED:-$here/../../shared}"
for d in Living CrossSeason_CoHOG_Dataset ESSEX3IN1_dataset corridor GardensPointWalking; do
  f="$shared/reference_outputs/vprbench_ground_truth/$d/ground_truth_new.npy"
  if [ -f "$f" ]; then cp "$f" "$out/vprbench_gt_$d.npy"; chmod u+w "$out/vprbench_gt_$d.npy"; fi
done
for d in Living ESSEX3IN1_dataset corridor; do
  f="$shared/reference_outputs/vprbench_ground_truth/$d/ground_truth.csv"
  if [ -f "$f" ]; then cp "$f" "$csv_out/vprbench_gt_$d.csv"; chmod u+w "$csv_out/vprbench_gt_$d.csv"; fi
done
echo "$(ls "$out" | wc -l) seed files in $out"
echo "$(ls "$csv_out" | wc -l) seed files in $csv_out"
