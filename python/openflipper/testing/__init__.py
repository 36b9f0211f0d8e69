"""openflipper.testing: image regression for pytest suites, ours and users'.

``assert_image_matches(image, reference)`` compares a snapshot with a
reference image (array, PNG path, or a case of a reference pool) by
per-pixel difference, mean brightness and histogram distance. The pytest
plug-in (registered as ``openflipper``) adds ``--of-accept``,
``--of-replace-references``, ``--of-reference-dir``, ``--of-results-dir``,
``--of-data-dir`` and the fixtures ``of_scene``, ``of_view``,
``of_data_dir`` and ``of_reference_pool``.
"""
from .assertions import assert_image_matches, settings
from .image_compare import Comparison, Criteria, Measurement, brightness, compare_images, diff_image, histogram_distance
from .reference_pool import ReferencePool

__all__ = ["assert_image_matches", "settings", "Criteria", "Comparison", "Measurement", "compare_images",
           "diff_image", "brightness", "histogram_distance", "ReferencePool"]
