#pragma once

#include <QImage>

#include "inkrig/base/error.h"
#include "inkrig/io/outline_file.h"

namespace inkrig::io {

/// Traces the silhouette of an image into outlines, 1 sketch unit per pixel, y up: the
/// image's bottom-left corner is (0, 0), its top-right corner (width, height).
///
/// The figure is the opaque part (alpha >= 128) when at least 1 % of the pixels are
/// transparent. Otherwise (no alpha channel, or an opaque background such as a full
/// background square) it is every pixel whose colour differs from the background colour, the
/// most common colour along the image's border, by more than options.backgroundTolerance;
/// partly transparent pixels are first blended over the background colour.
///
/// The boundary is found with marching squares (the figure 8-connected, sub-pixel positions
/// from the grey levels), closed along the image border, and simplified with
/// Douglas–Peucker (options.simplifyTolerance) without letting any outline cross itself or
/// another. Pieces and holes smaller than options.minSpeckFraction of the largest piece (or
/// under 2 square pixels) are dropped with a SpecksDropped warning. The outlines are simple,
/// pairwise disjoint, ordered as OutlineFile describes.
///
/// Fails with EmptyInput (a null image), NoForeground (no figure: every pixel matches the
/// background, or is transparent) or InvalidParameter (options.validate()).
Result<OutlineFile> traceImage(const QImage& image, const ReadOptions& options = {});

}  // namespace inkrig::io
