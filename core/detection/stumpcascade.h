#pragma once

#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <QString>

namespace tandem {

/**
 * @brief StumpCascade's windows past the image's edges: on each side set, every pyramid layer is
 * padded with its edge pixels by `reach` of the window (in the layer's pixels), so a window may lie
 * that share outside the image. None by default (OpenCV's raw hits).
 */
struct EdgePad
{
    double reach = 0.0;
    bool left = false;
    bool top = false;
    bool right = false;
    bool bottom = false;

    bool any() const { return reach > 0 && (left || top || right || bottom); }
};

/**
 * @brief The integral-image pyramid a StumpCascade scans: per scale the resized image and its
 *        sum, squared-sum and tilted integrals, as FeatureEvaluator::setImage builds them.
 *
 * Built by one cascade (StumpCascade::buildPyramid()) and scanned by every cascade of the same
 * window size (StumpCascade::scanPyramid()): the bank's cascades share one window, and the
 * gated search runs four of them over the same regions. It keeps its buffers from one build to
 * the next.
 */
class StumpPyramid
{
public:
    StumpPyramid();
    ~StumpPyramid();
    StumpPyramid(StumpPyramid&&) noexcept;
    StumpPyramid& operator=(StumpPyramid&&) noexcept;

    /** @brief Scales built. */
    int layers() const;

private:
    friend class StumpCascade;
    struct Data;
    std::unique_ptr<Data> m_data;
};

/**
 * @brief cv::integral's sum, squared sum (CV_32S, wrapping) and tilted integrals of an 8-bit
 *        image, written into planes of its size plus one (any row step); @p sqsum and
 *        @p tilted may be null. Vectorised where the CPU has AVX2 (StumpCascade::setVectorised).
 */
void integralImages(const cv::Mat& src, cv::Mat& sum, cv::Mat* sqsum, cv::Mat* tilted);

/**
 * @brief A stump-based cascade (HAAR or LBP) evaluated by Tandem itself, with the raw hits of
 *        OpenCV's.
 *
 * `cv::CascadeClassifier::detectMultiScale(minNeighbors = 0)` evaluates every window on its
 * own. This evaluator builds the same image pyramid and integral images, then, for HAAR,
 * computes the window variance and the first stage for a whole row of windows at once, in
 * loops the compiler vectorises; only the windows that pass the first stage go on, one by one,
 * through the rest. The arithmetic is OpenCV's step for step (float features, double stage
 * sums, its stage threshold epsilon, the skip of the next window after a first-stage
 * rejection), so the raw hits are the same rectangles. The tests compare them on real images.
 *
 * Covers the traincascade XML format with HAAR features (tilted included) or LBP features
 * (multi-block LBP codes with categorical stumps over 256 codes), and stumps (trees of depth
 * one): the formats Tandem's trainer writes and most of OpenCV's stock cascades. Anything else
 * (deeper trees, the old haartraining format) is refused by load(); the caller then uses
 * OpenCV. LBP cascades take the portable path only.
 */
class StumpCascade
{
public:
    StumpCascade();
    ~StumpCascade();
    StumpCascade(StumpCascade&&) noexcept;
    StumpCascade& operator=(StumpCascade&&) noexcept;

    /**
     * @brief Reads a cascade file.
     * @param why set to the reason when the file is not a stump-based HAAR or LBP cascade
     */
    bool load(const QString& path, QString* why = nullptr);

    bool isLoaded() const;
    cv::Size windowSize() const;

    /**
     * @brief All raw hits (no grouping) over @p grey, as detectMultiScale would return them.
     * @param grey 8-bit single-channel image
     * @param scaleFactor window growth per scale step (> 1)
     * @param minSize smallest window, 0x0 for none
     * @param maxSize largest window, 0x0 for the image size
     * @param pad windows past the edges (then hits may reach outside @p grey)
     */
    std::vector<cv::Rect> detectRaw(const cv::Mat& grey, double scaleFactor, cv::Size minSize,
        cv::Size maxSize, const EdgePad& pad = {}) const;

    /** @brief A raw hit with the pyramid layer and the position in it where it was found. */
    struct RawWindow
    {
        cv::Rect rect;     ///< in the image, as detectRaw() returns it
        int layer = 0;     ///< index of the pyramid layer
        cv::Point inLayer; ///< top-left corner of the window in that layer
    };

    /** @brief detectRaw() with the layer of every hit, for cutting out the exact window. */
    std::vector<RawWindow> detectRawWindows(const cv::Mat& grey, double scaleFactor,
        cv::Size minSize, cv::Size maxSize, const EdgePad& pad = {}) const;

    /**
     * @brief Builds the pyramid detectRawWindows() would scan for these arguments into @p into,
     *        with tilted integrals when @p tilted (needsTilted() of every cascade that will scan
     *        it), over both cores.
     */
    void buildPyramid(const cv::Mat& grey, double scaleFactor, cv::Size minSize, cv::Size maxSize,
        const EdgePad& pad, bool tilted, StumpPyramid& into) const;
    /** @brief True when this cascade reads tilted integrals. */
    bool needsTilted() const;
    /** @brief True for a HAAR cascade (it normalises by the squared sums); false for LBP. */
    bool readsSquares() const;
    /** @brief True when @p pyramid was built for this cascade's window with the planes it reads. */
    bool canScan(const StumpPyramid& pyramid) const;
    /**
     * @brief detectRawWindows() over a pyramid built by buildPyramid() (canScan() must hold):
     *        the same hits as detectRawWindows() with the pyramid's arguments.
     */
    std::vector<RawWindow> scanPyramid(const StumpPyramid& pyramid) const;

    /** @brief The resized image of pyramid layer @p layer of the last detection. */
    cv::Mat layerImage(int layer) const;

    /**
     * @brief Turns the AVX2 path off (or back on) for every cascade, e.g. to test the portable
     *        one; the AVX2 path is used only where the CPU has it.
     */
    static void setVectorised(bool enabled);
    /** @brief True when detectRaw() takes the AVX2 path. */
    static bool isVectorised();

private:
    struct Model;
    std::unique_ptr<Model> m_model;
};

} // namespace tandem
