#pragma once

#include <exception>

#include <opencv2/core.hpp>

#include <QString>

namespace tandem {

/**
 * @brief Runs @p work (on a worker thread) and turns an exception it throws into a message
 *        naming @p what, so that the work ends with that message and the window goes on.
 * @return empty when @p work returned normally
 */
template <typename Work> QString runGuarded(const QString& what, Work&& work)
{
    try {
        work();
        return {};
    } catch (const cv::Exception& e) {
        return QStringLiteral("%1 failed: OpenCV: %2").arg(what, QString::fromStdString(e.err));
    } catch (const std::exception& e) {
        return QStringLiteral("%1 failed: %2").arg(what, QString::fromUtf8(e.what()));
    } catch (...) {
        return QStringLiteral("%1 failed: an unknown exception").arg(what);
    }
}

} // namespace tandem
