from ._vprbench import (Dataset, Descriptor, Error, GroundTruth, Technique, __version__, evaluate,
                        evaluate_descriptors, load_dataset, load_ground_truth, run, techniques)
