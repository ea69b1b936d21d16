#pragma once
// One recorded session as the review's detail view shows it: SessionDetail (its row, the stored
// time series, its events and its timing statistics), read by ReportService::sessionDetailLoader
// on a connection of its own (read-only), so the query runs on a worker thread.
#include "report/report_service.hpp"
