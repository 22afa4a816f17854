/* Version and error strings. */
#include "mmg/mmg.h"

MMG_API unsigned mmg_version(void) { return (unsigned)MMG_VERSION_NUMBER; }

MMG_API const char *mmg_strerror(int err)
{
    switch (err) {
    case MMG_OK: return "success";
    case MMG_E_NULL: return "a required pointer argument is NULL";
    case MMG_E_STRUCT_SIZE: return "struct_size is not a layout this library knows";
    case MMG_E_RANGE: return "an argument is non-finite or out of range";
    case MMG_E_CONFIG: return "invalid configuration (see mmg_config_check)";
    case MMG_E_THRESHOLD: return "pump depth at or above the parametric threshold";
    case MMG_E_NOMEM: return "memory allocation failed";
    case MMG_E_BUFFER: return "caller buffer smaller than mmg_footprint()";
    case MMG_E_ALIGN: return "caller buffer not aligned to MMG_ALIGNMENT";
    case MMG_E_POSITIONS: return "too many distinct positions (MMG_MAX_POSITIONS)";
    case MMG_E_NUMERIC: return "numerical computation failed";
    case MMG_E_CAL_MAGIC: return "calibration table: bad magic (not a libmmg table)";
    case MMG_E_CAL_VERSION: return "calibration table: unsupported format version";
    case MMG_E_CAL_TRUNCATED: return "calibration table: truncated";
    case MMG_E_CAL_CRC: return "calibration table: CRC-32 mismatch (corrupt)";
    case MMG_E_CAL_FIELD: return "calibration table: field out of range or inconsistent";
    case MMG_E_CAL_MISMATCH: return "calibration table: built for a different configuration";
    case MMG_E_NO_CALIBRATION: return "no calibration table loaded";
    case MMG_E_TEMPERATURE: return "temperature outside the calibration table";
    case MMG_E_UNIDENTIFIABLE: return "calibration fit: parameters not identifiable from these runs";
    case MMG_E_NO_CONVERGENCE: return "calibration fit: no convergence";
    case MMG_E_INCONSISTENT: return "calibration fit: runs inconsistent with each other or the model";
    default: return "unknown error";
    }
}
