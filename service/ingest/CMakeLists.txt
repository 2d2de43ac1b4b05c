# The stateless sample checks alone (core, and mapping for a category vector; edge state reports too): the pipeline and the validation fuzz targets use them.
placegraph_library(placegraph_validation SOURCES validation.cc edge_state_validation.cc PUBLIC_LIBS placegraph_core placegraph_mapping)

# Intake: validation, statistics, the pipeline from robot samples to the store. No DDS, no SQLite.
placegraph_library(placegraph_ingest
  SOURCES
    held_samples.cc
    ingest_pipeline.cc
    ingest_pipeline_keyframe_wait.cc
    ingest_statistics.cc
    junction_mapper.cc
    mapping_worker.cc
    mapping_worker_rebuild.cc
    place_id_translation.cc
  PUBLIC_LIBS placegraph_core placegraph_validation placegraph_mapping placegraph_junction_layer placegraph_edge_objects placegraph_storage_api)

placegraph_add_test(place_id_translation_test SOURCES place_id_translation_test.cc LIBS placegraph_ingest LABELS unit)
placegraph_add_test(validation_test SOURCES validation_test.cc LIBS placegraph_validation LABELS unit)
placegraph_add_test(edge_state_validation_test SOURCES edge_state_validation_test.cc LIBS placegraph_validation LABELS unit)
placegraph_add_test(held_samples_test SOURCES held_samples_test.cc LIBS placegraph_ingest LABELS unit)
placegraph_add_test(ingest_statistics_test SOURCES ingest_statistics_test.cc LIBS placegraph_ingest LABELS unit)
placegraph_add_test(ingest_pipeline_test SOURCES ingest_pipeline_test.cc
  LIBS placegraph_ingest placegraph_storage_sqlite LABELS unit)
placegraph_add_test(mapping_worker_test SOURCES mapping_worker_test.cc mapping_worker_rebuild_test.cc
  LIBS placegraph_ingest placegraph_storage_sqlite LABELS unit)
placegraph_add_test(junction_mapper_test SOURCES junction_mapper_test.cc
  LIBS placegraph_ingest placegraph_storage_sqlite LABELS unit)
